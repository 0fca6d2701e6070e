// Linear critical speed of Wickens' elastically constrained wheelset (Wickens 1965, "The dynamic
// stability of railway vehicle wheelsets and bogies having profiled wheels", Int. J. Solids
// Struct. 1; Wickens 2003, Fundamentals of Rail Vehicle Dynamics): a wheelset of mass m
// and yaw inertia I held by a lateral stiffness ky and a yaw stiffness kψ, linear creep (f11, f22
// per wheel), conicity λ, rolling radius r0, contact half-span b. Its equations
//   m ÿ + 2 f22 ẏ/V − 2 f22 ψ + ky y = 0,   I ψ̈ + 2 f11 b² ψ̇/V + 2 f11 b λ y/r0 + kψ ψ = 0
// give by the Routh–Hurwitz criterion, for f11 = f22 = f,
//   1/Vc² = (I + m b²) λ / (r0 b (kψ + b² ky)) − (m kψ − I ky)² / (4 f² (I + m b²)(kψ + b² ky)),
// i.e. for m kψ = I ky the creep-independent closed form Vc² = r0 b (kψ + b² ky) / (λ (I + m b²)).
// The tests build that wheelset from the model's own parts (MultibodySystem, the S1002 / 60E1
// contact library with its creep forces, spin creepage, gravitational stiffness, the gyroscopic
// terms, the finite-difference Jacobian of ModalAnalysis) and check its linear critical speed
// (1) against the creep-independent closed form and (2), for m kψ ≠ I ky, against the
// Routh–Hurwitz criterion with the model's own f11 ≠ f22. Tolerance 5 %: what the equations
// leave out (spin creep, gravitational stiffness, roll and gyroscopic coupling) grows with the
// speed, 1.1 % at 84 m/s and 3.3 % at 167 m/s here; a wrong creep moment arm (b²), conicity,
// −Vψ creepage, spring placement, inertia or creep coefficient moves Vc by more.
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "dynamics_node/core/vehicle/EquilibriumSolver.hpp"
#include "dynamics_node/core/vehicle/FdJacobian.hpp"
#include "dynamics_node/core/vehicle/MultibodySystem.hpp"
#include "dynamics_node/tests/VehicleTestSupport.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

using Eigen::Vector3d;

/// Largest real part of the low-frequency (hunting, < 20 Hz) eigenvalues at the speed.
double huntingGrowthRate(MultibodySystem& sys, double speed_mps, double* frequency_Hz) {
  sys.setSpeed(speed_mps);
  const Eigen::VectorXd y = EquilibriumSolver::solve(sys).state;
  const Eigen::MatrixXd a = FdJacobian::compute(sys, 0.0, y, nullptr);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  double best = -1e300;
  for (int i = 0; i < es.eigenvalues().size(); ++i) {
    const std::complex<double> l = es.eigenvalues()[i];
    const double f = std::fabs(l.imag()) / (2.0 * std::acos(-1.0));
    if (f < 0.1 || f > 20.0) continue;
    if (l.real() > best) {
      best = l.real();
      if (frequency_Hz != nullptr) *frequency_Hz = f;
    }
  }
  return best;
}

/// Routh–Hurwitz critical speed of Wickens' wheelset with f11 ≠ f22 (per wheel): the quartic
/// a4 s⁴ + … + a0 of the two equations above is stable while H = a3 a2 a1 − a1² a4 − a3² a0 > 0.
double routhHurwitzCriticalSpeed(double m, double iYaw, double ky, double kPsi, double f11,
                                 double f22, double lambda, double r0, double b) {
  const auto hurwitz = [&](double v) {
    const double a4 = m * iYaw;
    const double a3 = 2.0 / v * (m * f11 * b * b + iYaw * f22);
    const double a2 = m * kPsi + iYaw * ky + 4.0 * f11 * f22 * b * b / (v * v);
    const double a1 = 2.0 / v * (f22 * kPsi + f11 * b * b * ky);
    const double a0 = ky * kPsi + 4.0 * f11 * f22 * b * lambda / r0;
    return a3 * a2 * a1 - a1 * a1 * a4 - a3 * a3 * a0;
  };
  double lo = 1.0, hi = 1000.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hurwitz(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// The wheelset of the tests on springs to the ground, its contact geometry and its linear
/// critical speed by bisection on the sign of the hunting growth rate.
struct SprungWheelset {
  static constexpr double m = 1800.0, iYaw = 1120.0, iSpin = 112.0, iRoll = 1120.0;  // ICE3 / MB
  static constexpr double wheelLoad_N = 65900.0;  // static wheel load of the paper car
  std::unique_ptr<WheelRailSetup> wr;
  double r0 = 0.0, b = 0.0, lambda = 0.0, f11 = 0.0, f22 = 0.0;

  SprungWheelset() {
    // S1002 on 60E1 1:40 at 1360 mm back-to-back: the nominal UIC pair, λ ≈ 0.11 at the centre.
    auto spec = test::paperCase().train.wheelRail;
    spec.flangeBack_mm = 1360.0;
    wr = std::make_unique<WheelRailSetup>(spec);
    // Contact geometry at the centre: rolling radius, half-span, conicity as half the slope of
    // Δr(y) (the linearisation the Jacobian sees; h small against the 0.5 mm of EN 15302).
    const auto centred = wr->geometry().solveRigid(0.0);
    r0 = 1e-3 * centred.leftContact().radius_mm;
    b = 1e-3 * centred.leftContact().yContact_mm;
    const double h_mm = 0.1;
    lambda = (wr->geometry().solveRigid(h_mm).deltaR_mm() -
              wr->geometry().solveRigid(-h_mm).deltaR_mm()) /
             (4.0 * h_mm);
  }

  /// Linear critical speed [m/s] with lateral stiffness ky and yaw stiffness kPsi; also sets
  /// f11, f22 (per wheel, the model's creep law at the centred equilibrium, creepage 1e-5).
  double criticalSpeed(double ky, double kPsi, double guess, double* frequency_Hz) {
    const auto& spec = wr->spec();
    const double r0Nominal = spec.r0_mm * 1e-3;
    MultibodySystem sys(wr->contact(), 10.0, r0Nominal, (0.5 * spec.flangeBack_mm + 70.0) * 1e-3);
    const int ground = sys.addFrame(AttachmentFrame{});
    AttachmentFrame f;
    f.origin_m = Vector3d(0.0, 0.0, r0Nominal);
    f.dof[1] = sys.addCoordinate(m);
    f.dof[2] = sys.addCoordinate(m);
    f.dof[3] = sys.addCoordinate(iRoll);
    f.dof[4] = sys.addCoordinate(iSpin);
    f.dof[5] = sys.addCoordinate(iYaw);
    const int ws = sys.addFrame(f);
    sys.addWheelset(ContactWheelset{ws, 0.0, iSpin});
    sys.markCyclic(f.dof[4]);
    sys.addConstantForce(f.dof[2], -m * 9.81 - 2.0 * wheelLoad_N);
    // One lateral spring at the centre, two longitudinal springs at ±b1 (kψ = 2 kx b1²).
    const double b1 = 1.0;
    const Vector3d centre(0.0, 0.0, r0Nominal);
    sys.addBushing(Bushing{Marker{ground, centre}, Marker{ws, Vector3d::Zero()},
                           Vector3d(0.0, ky, 0.0), Vector3d::Zero(), Vector3d::Zero()});
    for (int side = 0; side < 2; ++side) {
      const Vector3d p(0.0, (side == 0 ? 1.0 : -1.0) * b1, r0Nominal);
      sys.addBushing(Bushing{Marker{ground, p}, Marker{ws, p - centre},
                             Vector3d(kPsi / (2.0 * b1 * b1), 0.0, 0.0), Vector3d::Zero(),
                             Vector3d::Zero()});
    }
    // Creep coefficients of the left wheel at the centred equilibrium.
    const double v = 50.0, xi = 1e-5;
    sys.setSpeed(v);
    const Eigen::VectorXd y0 = EquilibriumSolver::solve(sys).state;
    contact::WheelPose pose;
    pose.zRel_m = y0[f.dof[2]];
    pose.speed_mps = v;
    pose.angularVelocity_rps = Vector3d(0.0, v / r0Nominal, 0.0);
    pose.velocity_mps = Vector3d(v, 0.0, 0.0);
    const contact::WheelForce base = wr->contact().evaluate(contact::Side::Left, pose);
    pose.velocity_mps = Vector3d(v, xi * v, 0.0);
    f22 = std::fabs(wr->contact().evaluate(contact::Side::Left, pose).force_N.y() -
                    base.force_N.y()) /
          xi;
    pose.velocity_mps = Vector3d(v * (1.0 + xi), 0.0, 0.0);
    f11 = std::fabs(wr->contact().evaluate(contact::Side::Left, pose).force_N.x() -
                    base.force_N.x()) /
          xi;

    double lo = 0.3 * guess, hi = 3.0 * guess;
    EXPECT_LT(huntingGrowthRate(sys, lo, nullptr), 0.0) << "unstable at " << lo << " m/s";
    EXPECT_GT(huntingGrowthRate(sys, hi, nullptr), 0.0) << "stable at " << hi << " m/s";
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (huntingGrowthRate(sys, mid, nullptr) < 0.0 ? lo : hi) = mid;
    }
    huntingGrowthRate(sys, hi, frequency_Hz);
    return 0.5 * (lo + hi);
  }
};

TEST(WickensWheelset, LinearCriticalSpeedIsTheClosedForm) {
  SprungWheelset w;
  ASSERT_GT(w.lambda, 0.05);
  // m kψ = I ky: the creep coefficients drop out of the closed form.
  const double ky = 4.0e6;                // [N/m]
  const double kPsi = w.iYaw / w.m * ky;  // [N·m/rad]
  const double vcClosed =
      std::sqrt(w.r0 * w.b * (kPsi + w.b * w.b * ky) / (w.lambda * (w.iYaw + w.m * w.b * w.b)));
  double fHunt = 0.0;
  const double vcModel = w.criticalSpeed(ky, kPsi, vcClosed, &fHunt);
  std::printf(
      "lambda %.4f r0 %.4f b %.4f: Vc model %.2f m/s (%.1f km/h), closed form %.2f m/s "
      "(%.1f km/h), hunting %.2f Hz\n",
      w.lambda, w.r0, w.b, vcModel, 3.6 * vcModel, vcClosed, 3.6 * vcClosed, fHunt);
  EXPECT_NEAR(vcModel, vcClosed, 0.05 * vcClosed);
}

TEST(WickensWheelset, CreepDependentCriticalSpeedIsRouthHurwitz) {
  // kψ five times I ky / m: the creep term of the closed form moves Vc by about 15 %,
  // so the critical speed depends on the creep coefficients (here the model's own, f11 ≠ f22).
  SprungWheelset w;
  const double ky = 4.0e6, kPsi = 5.0 * w.iYaw / w.m * ky;
  const double vcNoCreepTerm =
      std::sqrt(w.r0 * w.b * (kPsi + w.b * w.b * ky) / (w.lambda * (w.iYaw + w.m * w.b * w.b)));
  double fHunt = 0.0;
  const double vcModel = w.criticalSpeed(ky, kPsi, vcNoCreepTerm, &fHunt);
  const double vcRh =
      routhHurwitzCriticalSpeed(w.m, w.iYaw, ky, kPsi, w.f11, w.f22, w.lambda, w.r0, w.b);
  std::printf(
      "f11 %.3g f22 %.3g N: Vc model %.2f m/s, Routh-Hurwitz %.2f m/s, without the creep "
      "term %.2f m/s, hunting %.2f Hz\n",
      w.f11, w.f22, vcModel, vcRh, vcNoCreepTerm, fHunt);
  ASSERT_GT(std::fabs(vcRh - vcNoCreepTerm), 0.1 * vcRh);  // the creep term matters here
  EXPECT_NEAR(vcModel, vcRh, 0.05 * vcRh);
}

}  // namespace
}  // namespace railcosim::dynamics::vehicle
