// ArkodeIntegrator (docs/vehicle.md §5): the fixed-step ESDIRK ARK3(2)4L[2]SA of ARKODE
// (Kennedy & Carpenter 2003: third order, L-stable) on problems with closed-form solutions:
// a damped oscillator (x = e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t)), whose error must fall by
// 2³ when the step halves, and the stiff Prothero–Robinson problem y' = λ(y − sin t) + cos t
// (Prothero & Robinson 1974, y = sin t) at hλ = −10⁴, where an explicit method explodes. Then
// the contract the coupling relies on: a redo from the same start gives the same bits, a
// restart from saveState() continues bit for bit, and a failed step is reported, not thrown.
#include "dynamics_node/core/vehicle/ArkodeIntegrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

namespace railcosim::dynamics::vehicle {
namespace {

using vehicle::ArkodeIntegrator;
using vehicle::IntegratorSettings;

/// ẍ + 2ζω ẋ + ω² x = 0 with x(0) = 1, ẋ(0) = 0: 1 Hz, 5 % damping.
struct DampedOscillator {
  static constexpr double omega = 2.0 * 3.14159265358979323846, zeta = 0.05;
  static void rhs(double, const double* y, double* ydot) {
    ydot[0] = y[1];
    ydot[1] = -omega * omega * y[0] - 2.0 * zeta * omega * y[1];
  }
  static Eigen::MatrixXd jacobian() {
    Eigen::MatrixXd j(2, 2);
    j << 0.0, 1.0, -omega * omega, -2.0 * zeta * omega;
    return j;
  }
  static double exact(double t) {
    const double wd = omega * std::sqrt(1.0 - zeta * zeta);
    return std::exp(-zeta * omega * t) * (std::cos(wd * t) + zeta * omega / wd * std::sin(wd * t));
  }
};

/// |x(1 s) − exact| with coupling steps of 10 ms cut into `substeps` fixed steps.
double oscillatorError(int substeps) {
  IntegratorSettings s;
  s.substeps = substeps;
  ArkodeIntegrator integrator(2, &DampedOscillator::rhs, s, Eigen::Vector2d(1e-8, 1e-6), 1, 0);
  integrator.setJacobian(DampedOscillator::jacobian());
  Eigen::VectorXd y = Eigen::Vector2d(1.0, 0.0);
  for (int k = 0; k < 100; ++k) {
    if (!integrator.advance(0.01 * k, 0.01 * (k + 1), y)) return INFINITY;
    integrator.commitStep();
  }
  EXPECT_EQ(integrator.stats().steps, 100L * substeps);
  return std::fabs(y[0] - DampedOscillator::exact(1.0));
}

TEST(ArkodeIntegrator, ADampedOscillatorMatchesItsClosedFormToThirdOrder) {
  const double coarse = oscillatorError(5);  // h = 2 ms, ωh = 0.013
  const double fine = oscillatorError(10);   // h = 1 ms
  // Global error ~ C ωt (ωh)³ ≈ 1.5e-6 C at 1 ms; this method's C gives 2.9e-8; the bound
  // leaves a factor 3.
  EXPECT_LT(fine, 1e-7);
  // Third order: halving h divides the error by 8 (7 to 9 leaves room for the Newton tolerance
  // and rounding, both far below 1e-8 here; second order would give 4, fourth 16).
  EXPECT_GT(coarse / fine, 7.0) << coarse << " / " << fine;
  EXPECT_LT(coarse / fine, 9.0) << coarse << " / " << fine;
}

TEST(ArkodeIntegrator, TheStiffProtheroRobinsonProblemStaysOnItsSmoothSolution) {
  constexpr double lambda = -1.0e6;  // h λ = −10⁴ with h = 10 ms
  const auto rhs = [](double t, const double* y, double* ydot) {
    ydot[0] = lambda * (y[0] - std::sin(t)) + std::cos(t);
  };
  IntegratorSettings s;
  s.substeps = 1;
  ArkodeIntegrator integrator(1, rhs, s, Eigen::VectorXd::Constant(1, 1e-10));
  integrator.setJacobian(Eigen::MatrixXd::Constant(1, 1, lambda));
  Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(integrator.advance(0.01 * k, 0.01 * (k + 1), y)) << "step " << k;
    worst = std::max(worst, std::fabs(y[0] - std::sin(0.01 * (k + 1))));
  }
  // L-stability: the stiff mode is damped at once (an explicit method would amplify it by
  // |1 + hλ| ≈ 10⁴ per step). The error of a stiffly accurate ESDIRK on this problem is of
  // the order of its stage error over |hλ| (Hairer & Wanner, Solving ODEs II, §IV.15): here
  // 8e-12 at most; the bound leaves a factor 10 (one unstable step would give ~1e4 |y|).
  EXPECT_LT(worst, 1e-10);
}

TEST(ArkodeIntegrator, ARedoFromTheSameStartGivesTheSameBits) {
  IntegratorSettings s;
  ArkodeIntegrator integrator(2, &DampedOscillator::rhs, s, Eigen::Vector2d(1e-8, 1e-6), 1, 0);
  integrator.setJacobian(DampedOscillator::jacobian());
  Eigen::VectorXd y0 = Eigen::Vector2d(1.0, 0.0);
  ASSERT_TRUE(integrator.advance(0.0, 0.01, y0));
  integrator.commitStep();  // history for the stage predictor of the next step
  Eigen::VectorXd first = y0, second = y0;
  ASSERT_TRUE(integrator.advance(0.01, 0.02, first));
  ASSERT_TRUE(integrator.advance(0.01, 0.02, second));  // a sub-iteration redoing the step
  EXPECT_EQ(std::memcmp(first.data(), second.data(), 2 * sizeof(double)), 0);
}

TEST(ArkodeIntegrator, ARestoredIntegratorContinuesBitForBit) {
  IntegratorSettings s;
  const auto make = [&] {
    auto i = std::make_unique<ArkodeIntegrator>(2, &DampedOscillator::rhs, s,
                                                Eigen::Vector2d(1e-8, 1e-6), 1, 0);
    i->setJacobian(DampedOscillator::jacobian());
    return i;
  };
  auto original = make();
  Eigen::VectorXd y = Eigen::Vector2d(1.0, 0.0);
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(original->advance(0.01 * k, 0.01 * (k + 1), y));
    original->commitStep();
  }
  core::StateWriter out("tag", 3);
  original->saveState(out);
  auto restored = make();
  restored->setJacobian(Eigen::MatrixXd::Zero(2, 2));  // replaced by the saved one
  core::StateReader in(out.bytes(), "state", "tag", 3);
  restored->restoreState(in);
  EXPECT_EQ(restored->stats().steps, original->stats().steps);
  Eigen::VectorXd a = y, b = y;
  ASSERT_TRUE(original->advance(0.03, 0.04, a));
  ASSERT_TRUE(restored->advance(0.03, 0.04, b));
  EXPECT_EQ(std::memcmp(a.data(), b.data(), 2 * sizeof(double)), 0);
}

TEST(ArkodeIntegrator, ANonFiniteRightHandSideIsAFailedStepNotAnException) {
  const auto rhs = [](double, const double*, double* ydot) {
    ydot[0] = std::numeric_limits<double>::quiet_NaN();
  };
  IntegratorSettings s;
  ArkodeIntegrator integrator(1, rhs, s, Eigen::VectorXd::Constant(1, 1e-8));
  Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
  EXPECT_FALSE(integrator.advance(0.0, 0.01, y));
  EXPECT_EQ(integrator.stats().convergenceFailures, 1);
}

TEST(ArkodeIntegrator, InvalidSettingsAndTimesAreRefused) {
  IntegratorSettings s;
  s.substeps = 0;
  EXPECT_THROW(ArkodeIntegrator(2, &DampedOscillator::rhs, s, Eigen::Vector2d(1e-8, 1e-6)),
               std::invalid_argument);
  s.substeps = 2;
  EXPECT_THROW(ArkodeIntegrator(2, &DampedOscillator::rhs, s, Eigen::VectorXd::Constant(3, 1e-8)),
               std::invalid_argument);
  ArkodeIntegrator integrator(2, &DampedOscillator::rhs, s, Eigen::Vector2d(1e-8, 1e-6));
  Eigen::VectorXd y = Eigen::Vector2d(1.0, 0.0);
  EXPECT_THROW(integrator.advance(0.01, 0.01, y), std::invalid_argument);
}

}  // namespace
}  // namespace railcosim::dynamics::vehicle
