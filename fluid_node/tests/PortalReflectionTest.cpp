// Frequency-dependent reflection at an open portal (PortalBoundary radiation impedance): a small
// pulse travels to the portal of an empty duct; the spectra of the incident and the reflected
// pulse at a probe give R(ka). Checked against the model's own impedance
// Z = ρc·iωτ₁/(1 + iωτ₂) → R = (Z − ρc)/(Z + ρc), and against the unflanged open end of Levine &
// Schwinger (1948, Phys. Rev. 73) in the fits of Davies, Bento Coelho & Bhattacharya (1980,
// J. Sound Vib. 72(4)): |R| = 1 + 0.01336ka − 0.59079(ka)² + 0.33576(ka)³ − 0.06432(ka)⁴,
// end correction δ/a = 0.6133 − 0.1168(ka)² (ka < 0.5).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "fluid_node/core/TunnelFlowSolver.hpp"

namespace railcosim::fluid::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Reflection {
  double magnitude;
  double endCorrection_m;
};

class PortalReflection {
 public:
  explicit PortalReflection(bool radiation) {
    FlowSolverSettings s;
    s.length_m = kLength;
    s.cell_size_m = 0.5;
    s.duct_area_m2 = 70.0;
    s.duct_perimeter_m = 30.5;
    s.darcy_friction = 0.0;
    s.left = BoundaryKind::Transmissive;
    s.right = BoundaryKind::Portal;
    s.portal.entry_loss_coefficient = 0.0;
    s.portal.end_correction_factor = 0.61;
    s.portal.radiation = radiation;
    TunnelFlowSolver solver(s);
    const Atmosphere& atm = s.atmosphere;
    c_ = atm.soundSpeed();
    const double rho = atm.density();
    std::vector<Primitive> cells(solver.cellCount());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      // Right-running pulse: p' = ε g(x), u' = p'/(ρc), ρ' = p'/c² (one simple wave).
      const double xi = (solver.cellCentre_m(i) - kPulseX) / kPulseWidth;
      const double dp = kAmplitude * std::exp(-xi * xi);
      cells[i] = {rho + dp / (c_ * c_), dp / (rho * c_), atm.pressure_pa + dp};
    }
    solver.setPrimitives(cells);
    for (int n = 1; n * kDt <= kTEnd; ++n) {
      solver.advanceTo(n * kDt);
      p_.push_back(solver.gaugePressureAt(kProbe));
    }
  }

  /// R at the wavenumber k, corrected for the extra path 2(L − x_probe) of the reflection.
  Reflection at(double k) const {
    const double w = k * c_;
    const double split = 0.5 * ((kProbe - kPulseX) + (2.0 * kLength - kPulseX - kProbe)) / c_;
    std::complex<double> inc = 0.0, ref = 0.0;
    for (std::size_t n = 0; n < p_.size(); ++n) {
      const double t = static_cast<double>(n + 1) * kDt;
      const std::complex<double> e = std::exp(std::complex<double>(0.0, -w * t)) * p_[n];
      (t < split ? inc : ref) += e;
    }
    const std::complex<double> r =
        ref / inc * std::exp(std::complex<double>(0.0, w * 2.0 * (kLength - kProbe) / c_));
    return {std::abs(r), -std::arg(-r) / (2.0 * k)};
  }

  static constexpr double kLength = 400.0;
  static constexpr double kProbe = 200.0;
  static constexpr double kPulseX = 100.0;
  static constexpr double kPulseWidth = 8.0;
  static constexpr double kAmplitude = 20.0;
  static constexpr double kDt = 5e-4;
  static constexpr double kTEnd = 1.9;

 private:
  double c_ = 340.0;
  std::vector<double> p_;
};

TEST(PortalReflectionTest, PressureReleaseEndReflectsFullyWithoutDelay) {
  const PortalReflection pr(false);
  const double a = std::sqrt(70.0 / kPi);
  for (double ka : {0.1, 0.3, 0.5}) {
    const Reflection r = pr.at(ka / a);
    EXPECT_NEAR(r.magnitude, 1.0, 0.01) << "ka " << ka;  // numerical loss over 400 m of travel
    EXPECT_NEAR(r.endCorrection_m / a, 0.0, 0.03) << "ka " << ka;
  }
}

TEST(PortalReflectionTest, RadiatingEndFollowsItsImpedanceAndLevineSchwinger) {
  // Normalised by the pressure-release run (same path, same grid): only the end's R remains.
  const PortalReflection release(false);
  const PortalReflection pr(true);
  const double a = std::sqrt(70.0 / kPi);
  for (double ka : {0.1, 0.2, 0.3, 0.4, 0.5}) {
    const double k = ka / a;
    const Reflection r0 = release.at(k);
    Reflection r = pr.at(k);
    r.magnitude /= r0.magnitude;
    r.endCorrection_m -= r0.endCorrection_m;
    // The implemented impedance (end correction factor 0.61): z = Z/ρc = i·0.61ka/(1 + i·ka/2.44).
    const std::complex<double> z =
        std::complex<double>(0.0, 0.61 * ka) / std::complex<double>(1.0, ka / (4.0 * 0.61));
    const std::complex<double> rModel = (z - 1.0) / (z + 1.0);
    const double deltaModel = -std::arg(-rModel) / (2.0 * k);
    EXPECT_NEAR(r.magnitude, std::abs(rModel), 0.005) << ka;
    EXPECT_NEAR(r.endCorrection_m, deltaModel, 0.02 * a) << ka;
    // Levine–Schwinger: |R| within 0.01, δ within 5 % for ka ≤ 0.5.
    const double lsR = 1.0 + 0.01336 * ka - 0.59079 * ka * ka + 0.33576 * ka * ka * ka -
                       0.06432 * ka * ka * ka * ka;
    const double lsDelta = (0.6133 - 0.1168 * ka * ka) * a;
    EXPECT_NEAR(r.magnitude, lsR, 0.01) << ka;
    EXPECT_NEAR(r.endCorrection_m / lsDelta, 1.0, 0.05) << ka;
    std::printf(
        "ka %.1f: |R| %.4f (model %.4f, Levine-Schwinger %.4f), delta/a %.3f (model %.3f, "
        "L-S %.3f)\n",
        ka, r.magnitude, std::abs(rModel), lsR, r.endCorrection_m / a, deltaModel / a, lsDelta / a);
  }
}

}  // namespace
}  // namespace railcosim::fluid::core
