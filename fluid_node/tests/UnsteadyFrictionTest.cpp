// Unsteady wall friction (Zielke 1968 convolution with the Vardy & Brown 2003 turbulent
// weighting, J. Sound Vib. 259(5)): the sum-of-exponentials form against the closed-form
// weighting, its step response, its sinusoidal response against the analytic transform, and the
// damping of an acoustic standing wave in the flow solver against the linear dispersion relation.
#include "fluid_node/core/UnsteadyFriction.hpp"

#include "fluid_node/core/TunnelFlowSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

namespace railcosim::fluid::core {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kD = 9.2;       // paper-case tunnel hydraulic diameter [m]
constexpr double kNu = 1.46e-5;  // air at 288 K [m²/s]
constexpr double kMu = 1.789e-5;

TEST(UnsteadyFrictionTest, CStarFollowsVardyBrown) {
  // Vardy & Brown 2003: C* = 12.86/Re^κ, κ = log10(15.29/Re^0.0567); Re = 1e6 → κ = 0.84421,
  // Re^κ = 1.16210e5, C* = 1.10661e-4 (the published formula evaluated by hand).
  const UnsteadyFriction f(kD, kNu, 1e6);
  EXPECT_NEAR(f.cStar(), 1.10661e-4, 1e-9);
  EXPECT_NEAR(f.timeScale_s(), kD * kD / (4.0 * kNu), 1e-9);
}

TEST(UnsteadyFrictionTest, ExponentialSumMatchesTheWeightingFunction) {
  const UnsteadyFriction f(kD, kNu, 1e6);
  EXPECT_LE(f.termCount(), 20u);
  double worst = 0.0;
  for (double t = 1e-4; t <= 40.0; t *= 1.25) {
    worst = std::max(worst, std::fabs(f.weightApprox(t) / f.weight(t) - 1.0));
  }
  EXPECT_LT(worst, 1.5e-3);
}

TEST(UnsteadyFrictionTest, VelocityStepGivesTheWeightingFunction) {
  // τ_u(t) = (4μ/D)·Δu·W(t) after a velocity step Δu (Zielke 1968). The step is a ramp over the
  // first 10 µs, so compare with W at the ramp's mid-time.
  UnsteadyFriction f(kD, kNu, 3e6);
  std::vector<double> z(f.termCount(), 0.0);
  const double ramp = 1e-5;
  f.prepare(ramp);
  f.update(z.data(), 2.0);  // Δu = 2 m/s
  double t = ramp;
  for (double target : {1e-3, 1e-2, 0.1, 1.0, 10.0}) {
    const double h = (target - t) / 50.0;
    f.prepare(h);
    for (int k = 0; k < 50; ++k) f.update(z.data(), 0.0);
    t = target;
    const double exact = 4.0 * kMu / kD * 2.0 * f.weight(t - 0.5 * ramp);
    EXPECT_NEAR(f.shearStress(z.data(), kMu) / exact, 1.0, 2e-3) << "t = " << t;
  }
}

TEST(UnsteadyFrictionTest, SinusoidalVelocityMatchesTheAnalyticTransform) {
  // u = U sin ωt: τ_u → |G| U sin(ωt + arg G), G = (4μ/D)·iω·∫W e^(−iωt)dt
  // = (4μ/D)·iω·A*·√(πT)/√(iω + 1/(C*T)), T = D²/(4ν), A* = 1/(2√π). 1 and 10 Hz.
  for (double freq : {1.0, 10.0}) {
    UnsteadyFriction f(kD, kNu, 1e6);
    const double w = 2.0 * kPi * freq;
    const double T = f.timeScale_s();
    const std::complex<double> iw(0.0, w);
    const std::complex<double> g = 4.0 * kMu / kD * iw * (1.0 / (2.0 * std::sqrt(kPi))) *
                                   std::sqrt(kPi * T) / std::sqrt(iw + 1.0 / (f.cStar() * T));
    std::vector<double> z(f.termCount(), 0.0);
    const int perPeriod = 400;
    const double h = 1.0 / (freq * perPeriod);
    f.prepare(h);
    const int periods = 200;  // the start-up transient decays like t^(−3/2)
    double u = 0.0, a = 0.0, b = 0.0;
    for (int n = 1; n <= periods * perPeriod; ++n) {
      const double t = n * h;
      const double un = std::sin(w * t);
      f.update(z.data(), un - u);
      u = un;
      if (n > (periods - 1) * perPeriod) {  // project the last period on sin and cos
        const double tau = f.shearStress(z.data(), kMu);
        a += tau * std::sin(w * t) * 2.0 / perPeriod;
        b += tau * std::cos(w * t) * 2.0 / perPeriod;
      }
    }
    const std::complex<double> got(a, b);  // τ = a sin + b cos = Im(got·e^(iωt)) for U = 1
    EXPECT_NEAR(std::abs(got) / std::abs(g), 1.0, 0.01) << freq << " Hz";
    EXPECT_NEAR(std::arg(got), std::arg(g), 0.01) << freq << " Hz";
    // A Stokes-layer-like response: the shear leads the velocity by ≈ 45°.
    EXPECT_NEAR(std::arg(g), kPi / 4.0, 0.05);
  }
}

// Standing acoustic wave in a periodic duct (D = 0.1 m, one wavelength of 68 m, ≈ 5 Hz), started
// from rest, with the unsteady friction only (λ = 0). Linear acoustics with the wall shear
// τ_u = G(s)·u: ρ s u + i k p = −(4/D) G u, s p + ρc² i k u = 0 → s² + c²k² + (4/(ρD)) s G(s) = 0,
// G(s) = (4μ/D)·s·A*√(πT)/√(s + 1/(C*T)). The root's real part is the decay rate; the solver's
// rate is measured as the slope of ln(amplitude with / amplitude without) between 1 and 3 s
// (the numerical damping, the same in both runs, cancels).
double standingWaveAmplitudeRatioSlope(double* analyticRate) {
  const double length = 68.0, d = 0.1;
  auto run = [&](UnsteadyFrictionModel model) {
    FlowSolverSettings s;
    s.length_m = length;
    s.cell_size_m = 0.5;
    s.duct_area_m2 = kPi * d * d / 4.0;
    s.duct_perimeter_m = kPi * d;
    s.darcy_friction = 0.0;
    s.left = s.right = BoundaryKind::Periodic;
    s.unsteady_friction = model;
    s.unsteady_friction_reynolds = 1e5;
    TunnelFlowSolver solver(s);
    const Atmosphere& atm = s.atmosphere;
    const double c = atm.soundSpeed(), k = 2.0 * kPi / length;
    std::vector<Primitive> cells(solver.cellCount());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const double dp = 20.0 * std::cos(k * solver.cellCentre_m(i));
      cells[i] = {atm.density() + dp / (c * c), 0.0, atm.pressure_pa + dp};
    }
    solver.setPrimitives(cells);
    // Peak |projection on cos kx| in each half period: the envelope at ≈ 1 s and ≈ 3 s.
    const double halfPeriod = length / (2.0 * c);
    std::vector<double> envelope;
    double best = 0.0;
    int n = 0;
    for (double t = 1e-3; t <= 3.0 + 1e-9; t += 1e-3) {
      solver.advanceTo(t);
      double a = 0.0;
      for (std::size_t i = 0; i < cells.size(); ++i)
        a += (solver.primitive(i).p - atm.pressure_pa) * std::cos(k * solver.cellCentre_m(i));
      best = std::max(best, std::fabs(a));
      if (t >= (n + 1) * halfPeriod) {
        envelope.push_back(best);
        best = 0.0;
        ++n;
      }
    }
    return envelope;
  };
  const std::vector<double> off = run(UnsteadyFrictionModel::None);
  const std::vector<double> on = run(UnsteadyFrictionModel::VardyBrown);
  const double halfPeriod = length / (2.0 * Atmosphere{}.soundSpeed());
  const std::size_t i1 = static_cast<std::size_t>(1.0 / halfPeriod);
  const std::size_t i2 = std::min(on.size(), off.size()) - 1;
  const double slope = -(std::log(on[i2] / off[i2]) - std::log(on[i1] / off[i1])) /
                       (static_cast<double>(i2 - i1) * halfPeriod);
  // Analytic root near s = iω₀ (Newton in the complex plane).
  const Atmosphere atm;
  const double rho = atm.density(), c = atm.soundSpeed(), k = 2.0 * kPi / length;
  const UnsteadyFriction f(d, atm.dynamicViscosity() / rho, 1e5);
  const double T = f.timeScale_s();
  auto g = [&](std::complex<double> z) {
    return 4.0 * atm.dynamicViscosity() / d * z * (1.0 / (2.0 * std::sqrt(kPi))) *
           std::sqrt(kPi * T) / std::sqrt(z + 1.0 / (f.cStar() * T));
  };
  auto disp = [&](std::complex<double> z) {
    return z * z + c * c * k * k + 4.0 / (rho * d) * z * g(z);
  };
  std::complex<double> z(0.0, c * k);
  for (int it = 0; it < 50; ++it) {
    const std::complex<double> h(1e-6 * c * k, 0.0);
    const std::complex<double> step = disp(z) / ((disp(z + h) - disp(z - h)) / (2.0 * h));
    z -= step;
    if (std::abs(step) < 1e-12 * c * k) break;
  }
  *analyticRate = -z.real();
  return slope;
}

TEST(UnsteadyFrictionTest, StandingWaveDecaysAtTheDispersionRelationRate) {
  double analytic = 0.0;
  const double measured = standingWaveAmplitudeRatioSlope(&analytic);
  std::printf("standing wave, D = 0.1 m, 5 Hz: decay rate %.4f 1/s, linear theory %.4f 1/s\n",
              measured, analytic);
  EXPECT_GT(analytic, 0.05);  // the effect is large enough to be measured
  EXPECT_NEAR(measured, analytic, 0.10 * analytic);
}

}  // namespace
}  // namespace railcosim::fluid::core
