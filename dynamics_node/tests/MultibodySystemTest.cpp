// MultibodySystem (docs/vehicle.md §2) on systems small enough to solve by hand, without
// wheel–rail contact: a free body under a constant force (x = F t² / 2m, integrated with the
// model's own ArkodeIntegrator, exact for a quadratic trajectory), a mass on a spring-damper
// (natural frequency √(k/m), damping ratio c / 2√(km)), the bounce and pitch of a body on two
// springs (√(2k/m), √(2k a²/I); e.g. Wickens, Fundamentals of Rail Vehicle Dynamics, §2), the
// moment r × F of a force at a lever arm, a Maxwell damper's internal state and the load inputs.
#include "dynamics_node/core/vehicle/MultibodySystem.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "dynamics_node/core/vehicle/ArkodeIntegrator.hpp"
#include "dynamics_node/core/vehicle/FdJacobian.hpp"
#include "dynamics_node/tests/VehicleTestSupport.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

using Eigen::Vector3d;

/// A system at 50 m/s; its contact is never evaluated (no wheelsets).
MultibodySystem emptySystem() {
  return MultibodySystem(test::sharedWheelRail()->contact(), 50.0, 0.46, 0.75);
}

/// A frame of the ground: every motion component locked.
int groundFrame(MultibodySystem& sys) {
  return sys.addFrame(AttachmentFrame{});
}

/// A frame at the origin moved by coordinate z (vertical) and, if given, pitch.
int bodyFrame(MultibodySystem& sys, int z, int pitch = -1) {
  AttachmentFrame f;
  f.dof[static_cast<std::size_t>(Component::Z)] = z;
  f.dof[static_cast<std::size_t>(Component::Pitch)] = pitch;
  return sys.addFrame(f);
}

Eigen::VectorXd rhsAt(const MultibodySystem& sys, const Eigen::VectorXd& y,
                      const double* loads = nullptr) {
  Eigen::VectorXd ydot(sys.stateSize());
  sys.rhs(0.0, y.data(), ydot.data(), loads);
  return ydot;
}

/// Eigenvalues of the finite-difference Jacobian at rest, sorted by imaginary part.
std::vector<std::complex<double>> eigenvalues(const MultibodySystem& sys) {
  const Eigen::MatrixXd a =
      FdJacobian::compute(sys, 0.0, Eigen::VectorXd::Zero(sys.stateSize()), nullptr);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  std::vector<std::complex<double>> out;
  for (int i = 0; i < es.eigenvalues().size(); ++i) out.push_back(es.eigenvalues()[i]);
  std::sort(out.begin(), out.end(), [](auto l, auto r) { return l.imag() < r.imag(); });
  return out;
}

// Central differences of a linear right-hand side are exact but for rounding (1e-6 steps on
// forces of order k·1e-6): 1e-6 relative is far below any modelling error and far above that.
constexpr double kFdTolerance = 1e-6;

TEST(MultibodySystem, AFreeBodyUnderAConstantForceFollowsFt2Over2m) {
  MultibodySystem sys = emptySystem();
  const double m = 2.0, F = 3.0;  // [kg], [N]
  const int x = sys.addCoordinate(m);
  sys.addConstantForce(x, F);
  ASSERT_EQ(sys.stateSize(), 2);
  const Eigen::VectorXd ydot = rhsAt(sys, Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(ydot[1], F / m);

  IntegratorSettings settings;
  settings.substeps = 4;
  ArkodeIntegrator integrator(
      sys.stateSize(), [&](double t, const double* y, double* yd) { sys.rhs(t, y, yd, nullptr); },
      settings, Eigen::Vector2d(1e-8, 1e-6), sys.nq(), sys.ns());
  integrator.setJacobian(FdJacobian::compute(sys, 0.0, Eigen::Vector2d::Zero(), nullptr));
  Eigen::VectorXd y = Eigen::Vector2d::Zero();
  const double dt = 0.1;
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(integrator.advance(k * dt, (k + 1) * dt, y));
  // A third-order method integrates a quadratic trajectory exactly: what is left is rounding.
  EXPECT_NEAR(y[0], F * 1.0 * 1.0 / (2.0 * m), 1e-12);
  EXPECT_NEAR(y[1], F * 1.0 / m, 1e-12);
}

TEST(MultibodySystem, AMassOnASpringDamperHasFrequencySqrtKOverMAndItsDampingRatio) {
  MultibodySystem sys = emptySystem();
  const double m = 1000.0, k = 4.0e5, c = 4000.0;  // ω = 20 rad/s, ζ = c / (2√(km)) = 0.1
  const int z = sys.addCoordinate(m);
  Bushing spring;
  spring.a.frame = groundFrame(sys);
  spring.b.frame = bodyFrame(sys, z);
  spring.stiffness_N_m = Vector3d(0.0, 0.0, k);
  spring.damping_Ns_m = Vector3d(0.0, 0.0, c);
  sys.addBushing(spring);
  const auto ev = eigenvalues(sys);
  ASSERT_EQ(ev.size(), 2u);
  const double omega = std::sqrt(k / m), zeta = c / (2.0 * std::sqrt(k * m));
  EXPECT_NEAR(std::abs(ev[1]), omega, kFdTolerance * omega);  // |λ| = ω for any damping
  EXPECT_NEAR(-ev[1].real() / std::abs(ev[1]), zeta, kFdTolerance);
  EXPECT_NEAR(ev[1].imag(), omega * std::sqrt(1.0 - zeta * zeta), kFdTolerance * omega);
  // Hooke's law at a displacement: v̇ = −k z / m.
  EXPECT_NEAR(rhsAt(sys, Eigen::Vector2d(0.01, 0.0))[1], -k * 0.01 / m, 1e-12);
}

TEST(MultibodySystem, ABodyOnTwoSpringsBouncesAtSqrt2kOverMAndPitchesAtSqrt2ka2OverI) {
  MultibodySystem sys = emptySystem();
  const double m = 1000.0, inertia = 500.0, k = 1.0e5, a = 2.0;
  const int z = sys.addCoordinate(m);
  const int pitch = sys.addCoordinate(inertia);
  const int ground = groundFrame(sys), body = bodyFrame(sys, z, pitch);
  for (const double x : {-a, a}) {
    Bushing spring;
    spring.a = Marker{ground, Vector3d(x, 0.0, 0.0)};
    spring.b = Marker{body, Vector3d(x, 0.0, 0.0)};
    spring.stiffness_N_m = Vector3d(0.0, 0.0, k);
    sys.addBushing(spring);
  }
  const auto ev = eigenvalues(sys);
  ASSERT_EQ(ev.size(), 4u);
  const double bounce = std::sqrt(2.0 * k / m), pitching = std::sqrt(2.0 * k * a * a / inertia);
  ASSERT_LT(bounce, pitching);  // 14.1 and 40 rad/s: the positive imaginary parts in order
  EXPECT_NEAR(ev[2].imag(), bounce, kFdTolerance * bounce);
  EXPECT_NEAR(ev[3].imag(), pitching, kFdTolerance * pitching);
  EXPECT_NEAR(ev[2].real(), 0.0, kFdTolerance * bounce);  // undamped
  EXPECT_NEAR(ev[3].real(), 0.0, kFdTolerance * pitching);
}

TEST(MultibodySystem, AForceAtALeverArmGivesTheMomentRCrossF) {
  MultibodySystem sys = emptySystem();
  const double m = 1000.0, inertia = 500.0, a = 2.0, P = 1.0e4;
  const int z = sys.addCoordinate(m);
  const int pitch = sys.addCoordinate(inertia);
  Bushing preload;  // a pure preload P upwards at x = a on the body
  preload.a = Marker{groundFrame(sys), Vector3d(a, 0.0, 0.0)};
  preload.b = Marker{bodyFrame(sys, z, pitch), Vector3d(a, 0.0, 0.0)};
  preload.preload_N = Vector3d(0.0, 0.0, P);
  sys.addBushing(preload);
  const Eigen::VectorXd ydot = rhsAt(sys, Eigen::VectorXd::Zero(4));
  // (a, 0, 0) × (0, 0, P) = (0, −a P, 0): nose up is negative pitch (y to the left).
  EXPECT_EQ(ydot[2 + z], P / m);
  EXPECT_EQ(ydot[2 + pitch], -a * P / inertia);
}

TEST(MultibodySystem, AMaxwellDamperStrokeRelaxesAtKsOverC) {
  MultibodySystem sys = emptySystem();
  const double m = 1000.0, c = 1.0e4, ks = 1.0e6;
  const int z = sys.addCoordinate(m);
  MaxwellDamper d;
  d.a.frame = groundFrame(sys);
  d.b.frame = bodyFrame(sys, z);
  d.damping_Ns_m = c;
  d.seriesStiffness_N_m = ks;
  sys.addMaxwellDamper(d);
  ASSERT_EQ(sys.ns(), 1);
  ASSERT_EQ(sys.stateSize(), 3);
  // δ = 0.01 m, stroke s = 0.002 m: f = ks (δ − s) = 8000 N, ṡ = f / c = 0.8 m/s, the body is
  // pushed back with f.
  const Eigen::VectorXd ydot = rhsAt(sys, Eigen::Vector3d(0.01, 0.0, 0.002));
  const double f = ks * (0.01 - 0.002);
  EXPECT_NEAR(ydot[2], f / c, 1e-12);
  EXPECT_NEAR(ydot[1], -f / m, 1e-12);
}

TEST(MultibodySystem, LoadInputsActOnTheFreeComponentsOfTheirFrame) {
  MultibodySystem sys = emptySystem();
  const double m = 1000.0, inertia = 500.0;
  const int z = sys.addCoordinate(m);
  const int pitch = sys.addCoordinate(inertia);
  const int input = sys.addLoadInput(bodyFrame(sys, z, pitch));
  ASSERT_EQ(input, 0);
  ASSERT_EQ(sys.loadInputs(), 1);
  // Force (fx, fy, fz) and moment (mx, my, mz), track frame; x, y, roll and yaw are locked.
  const double loads[6] = {1.0e5, 2.0e5, -3.0e3, 4.0e5, 250.0, 6.0e5};
  const Eigen::VectorXd ydot = rhsAt(sys, Eigen::VectorXd::Zero(4), loads);
  EXPECT_EQ(ydot[2 + z], -3.0e3 / m);
  EXPECT_EQ(ydot[2 + pitch], 250.0 / inertia);
  EXPECT_EQ(rhsAt(sys, Eigen::VectorXd::Zero(4), nullptr)[2 + z], 0.0);
}

TEST(MultibodySystem, NonPhysicalParametersAreRefused) {
  const auto& contact = test::sharedWheelRail()->contact();
  EXPECT_THROW(MultibodySystem(contact, 0.0, 0.46, 0.75), std::invalid_argument);
  MultibodySystem sys = emptySystem();
  EXPECT_THROW(sys.addCoordinate(0.0), std::invalid_argument);
  MaxwellDamper d;
  d.damping_Ns_m = 1.0e4;  // no series stiffness
  EXPECT_THROW(sys.addMaxwellDamper(d), std::invalid_argument);
}

}  // namespace
}  // namespace railcosim::dynamics::vehicle
