#include "dynamics_node/core/track/MovingTrackSection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "dynamics_node/core/track/TrackReceptance.hpp"

namespace railcosim::dynamics::track {
namespace {

using cd = std::complex<double>;

/// Phase weight of the fit: 10° of phase error count as much as 10 % of magnitude error.
constexpr double kPhaseWeight_per_rad = 0.1 / (10.0 * 3.14159265358979 / 180.0);

/// Largest error over the frequency grid: the larger of |α_model/α_ref| − 1 (magnitude) and the
/// weighted phase difference.
template <class Model>
double maxError(const Model& model, const std::vector<double>& w, const std::vector<cd>& ref) {
  double e = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const cd r = model(w[i]) / ref[i];
    e = std::max({e, std::fabs(std::abs(r) - 1.0), kPhaseWeight_per_rad * std::fabs(std::arg(r))});
  }
  return e;
}

/// Minimax fit of up to three positive factors (start 1 each) by a grid of ±span around the best
/// point, refined three times by 10. error(x) for x of size dims.
template <class Error>
std::array<double, 3> gridFit(const Error& error, int dims, double& best) {
  std::array<double, 3> c{{1.0, 1.0, 1.0}};
  double span = 1.0;
  const int h = dims == 3 ? 10 : 20;
  best = 1e300;
  for (int level = 0; level < 4; ++level) {
    const std::array<double, 3> c0 = c;
    for (int i = -h; i <= h; ++i) {
      for (int j = -h; j <= h; ++j) {
        for (int k = dims == 3 ? -h : 0; k <= (dims == 3 ? h : 0); ++k) {
          const std::array<double, 3> x{
              {c0[0] + span * i / h, c0[1] + span * j / h, c0[2] + span * k / h}};
          if (x[0] <= 0.0 || x[1] <= 0.0 || x[2] <= 0.0) continue;
          const double e = error(x);
          if (e < best) best = e, c = x;
        }
      }
    }
    span /= 5.0;
  }
  return c;
}

}  // namespace

MovingTrackSection MovingTrackSection::fit(const SlabTrackParams& p, double band_Hz) {
  if (!(band_Hz > 0.0)) throw std::invalid_argument("track: fit band must be > 0");
  const double pi = std::acos(-1.0);
  std::vector<double> w;
  for (int i = 0; i <= 100; ++i) w.push_back(2.0 * pi * band_Hz * i / 100.0);
  std::vector<cd> refV, refL;
  for (double wi : w) {
    refV.push_back(TrackReceptance::vertical(p, wi));
    refL.push_back(TrackReceptance::lateral(p, wi));
  }
  MovingTrackSection s;
  const double a = p.fastenerSpacing_m;

  // Vertical. Decay lengths 2/β of the rail on its pads and of the slab on its support (the
  // static point stiffness of a beam on a Winkler foundation is k'·2/β) set the scale of each
  // layer; the static stiffness is matched exactly by the slab support.
  const double kp = p.padVerticalStiffness_N_m / a;
  const double betaR = std::pow(kp / (4.0 * p.railBendingVertical_Nm2()), 0.25);
  const double betaS = std::pow(p.supportStiffness_N_m2 / (4.0 * p.slabBending_Nm2()), 0.25);
  const double lR = 2.0 / betaR, lS = 2.0 / betaS;
  s.padStiffness_N_m = kp * lR;
  const double kStatic = 1.0 / refV[0].real();
  const double slabCompliance = 1.0 / kStatic - 1.0 / s.padStiffness_N_m;
  if (!(slabCompliance > 0.0)) {
    throw std::invalid_argument("track: the slab support is too stiff to fit a section");
  }
  s.supportStiffness_N_m = 1.0 / slabCompliance;
  // Slab layer: the low-frequency expansion of a Winkler beam's receptance, (1 − mω²/k)^(−3/4),
  // gives the modal mass ¾·m'·2/β of the slab on its support; damping likewise.
  s.slabMass_kg = 0.75 * p.slabMass_kg_m * lS;
  s.supportDamping_Ns_m = 0.75 * p.supportDamping_Ns_m2 * lS;
  auto verticalSection = [&](const std::array<double, 3>& x) {
    MovingTrackSection t = s;
    t.railMass_kg = x[0] * p.railMass_kg_m * lR;
    t.padDamping_Ns_m = x[1] * p.padVerticalDamping_Ns_m / a * lR;
    return t;
  };
  const auto xv = gridFit(
      [&](const std::array<double, 3>& x) {
        const MovingTrackSection t = verticalSection(x);
        return maxError([&](double wi) { return t.verticalReceptance(wi); }, w, refV);
      },
      2, s.fitErrorVertical);
  const MovingTrackSection fittedV = verticalSection(xv);
  s.railMass_kg = fittedV.railMass_kg;
  s.padDamping_Ns_m = fittedV.padDamping_Ns_m;

  // Lateral: one layer.
  const double kl = p.padLateralStiffness_N_m / a;
  const double betaL = std::pow(kl / (4.0 * p.railBendingLateral_Nm2()), 0.25);
  const double lL = 2.0 / betaL;
  s.padLateralStiffness_N_m = 1.0 / refL[0].real();
  auto lateralSection = [&](const std::array<double, 3>& x) {
    MovingTrackSection t = s;
    t.railLateralMass_kg = x[0] * p.railMass_kg_m * lL;
    t.padLateralDamping_Ns_m = x[1] * p.padLateralDamping_Ns_m / a * lL;
    return t;
  };
  const auto xl = gridFit(
      [&](const std::array<double, 3>& x) {
        const MovingTrackSection t = lateralSection(x);
        return maxError([&](double wi) { return t.lateralReceptance(wi); }, w, refL);
      },
      2, s.fitErrorLateral);
  const MovingTrackSection fittedL = lateralSection(xl);
  s.railLateralMass_kg = fittedL.railLateralMass_kg;
  s.padLateralDamping_Ns_m = fittedL.padLateralDamping_Ns_m;
  return s;
}

std::complex<double> MovingTrackSection::verticalReceptance(double w) const {
  const cd zp(padStiffness_N_m, w * padDamping_Ns_m);
  const cd zs(supportStiffness_N_m, w * supportDamping_Ns_m);
  const cd a11 = zp - railMass_kg * w * w;
  const cd a22 = zp + zs - slabMass_kg * w * w;
  return a22 / (a11 * a22 - zp * zp);
}

std::complex<double> MovingTrackSection::lateralReceptance(double w) const {
  return 1.0 / cd(padLateralStiffness_N_m - railLateralMass_kg * w * w, w * padLateralDamping_Ns_m);
}

}  // namespace railcosim::dynamics::track
