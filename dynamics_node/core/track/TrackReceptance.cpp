#include "dynamics_node/core/track/TrackReceptance.hpp"

#include <cmath>

namespace railcosim::dynamics::track {
namespace {

using cd = std::complex<double>;

/// (1/π) ∫₀^∞ dκ / D(κ) for a dynamic stiffness D that grows like EI κ⁴: composite Simpson on
/// [0, κmax] (κmax = 40 wavelengths of the static decay, where the integrand is 1e-6 of its
/// peak), the tail from its asymptote EI κ⁴.
template <class Stiffness>
cd wavenumberIntegral(const Stiffness& D, double bending_Nm2, double kappaScale_1_m) {
  const double kmax = 40.0 * kappaScale_1_m;
  const int n = 8000;  // even
  const double h = kmax / n;
  cd sum = 1.0 / D(0.0) + 1.0 / D(kmax);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) / D(i * h);
  const cd body = sum * h / 3.0;
  const cd tail = 1.0 / (3.0 * bending_Nm2 * kmax * kmax * kmax);
  return (body + tail) / std::acos(-1.0);
}

}  // namespace

cd TrackReceptance::vertical(const SlabTrackParams& p, double w) {
  const double a = p.fastenerSpacing_m;
  const cd kp = cd(p.padVerticalStiffness_N_m, w * p.padVerticalDamping_Ns_m) / a;
  const cd ks = cd(p.supportStiffness_N_m2, w * p.supportDamping_Ns_m2);
  const double ei = p.railBendingVertical_Nm2(), eis = p.slabBending_Nm2();
  const double mr = p.railMass_kg_m, ms = p.slabMass_kg_m;
  auto D = [&](double k) {
    const double k4 = k * k * k * k;
    const cd slab = eis * k4 - ms * w * w + kp + ks;
    return ei * k4 - mr * w * w + kp - kp * kp / slab;
  };
  const double beta = std::pow(std::abs(kp) / (4.0 * ei), 0.25);
  return wavenumberIntegral(D, ei, std::max(beta, 0.5));
}

cd TrackReceptance::lateral(const SlabTrackParams& p, double w) {
  const cd kp = cd(p.padLateralStiffness_N_m, w * p.padLateralDamping_Ns_m) / p.fastenerSpacing_m;
  const double ei = p.railBendingLateral_Nm2(), mr = p.railMass_kg_m;
  auto D = [&](double k) { return ei * k * k * k * k - mr * w * w + kp; };
  const double beta = std::pow(std::abs(kp) / (4.0 * ei), 0.25);
  return wavenumberIntegral(D, ei, std::max(beta, 0.5));
}

}  // namespace railcosim::dynamics::track
