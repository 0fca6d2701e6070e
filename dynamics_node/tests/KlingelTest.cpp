// A free wheelset at low speed after a lateral offset oscillates with Klingel's kinematic
// wavelength λ = 2π √(r0 b0 / λe) (references.md; Klingel 1883), λe the equivalent conicity of
// the S1002 / 60E1 1:40 pair at the measured amplitude (ContactGeometry::equivalentConicity,
// harmonic linearisation), b0 the half distance of the centred contact points. The wheelset is
// the model's own: MultibodySystem with the contact library, ARKODE integration.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "dynamics_node/core/vehicle/ArkodeIntegrator.hpp"
#include "dynamics_node/core/vehicle/EquilibriumSolver.hpp"
#include "dynamics_node/core/vehicle/FdJacobian.hpp"
#include "dynamics_node/core/vehicle/MultibodySystem.hpp"
#include "dynamics_node/tests/VehicleTestSupport.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

TEST(Klingel, FreeWheelsetOscillatesWithTheKinematicWavelength) {
  const auto wr = test::sharedWheelRail();
  const auto& spec = wr->spec();
  const double r0 = spec.r0_mm * 1e-3;
  const double speed = 5.0;  // [m/s] low speed: creep forces dominate inertia
  MultibodySystem sys(wr->contact(), speed, r0, (0.5 * spec.flangeBack_mm + 70.0) * 1e-3);
  AttachmentFrame f;
  f.origin_m = Eigen::Vector3d(0.0, 0.0, r0);
  const double mass = 1800.0;  // ICE3 wheelset (vehicle_crh3.yaml)
  f.dof[1] = sys.addCoordinate(mass);
  f.dof[2] = sys.addCoordinate(mass);
  f.dof[3] = sys.addCoordinate(1120.0);
  f.dof[4] = sys.addCoordinate(112.0);
  f.dof[5] = sys.addCoordinate(1120.0);
  const int frame = sys.addFrame(f);
  sys.addWheelset(ContactWheelset{frame, 0.0, 112.0});
  sys.markCyclic(f.dof[4]);
  const double wheelLoad = 65900.0;  // static wheel load of the paper car [N]
  sys.addConstantForce(f.dof[2], -mass * 9.81 - 2.0 * wheelLoad);

  Eigen::VectorXd y = EquilibriumSolver::solve(sys).state;
  // Initial yaw instead of a lateral offset (no vertical jump of the contact): the kinematic
  // oscillation then has the amplitude ψ0·λ/2π ≈ 2 mm.
  y[f.dof[5]] += 4e-4;
  IntegratorSettings is;
  Eigen::VectorXd atol = Eigen::VectorXd::Constant(sys.stateSize(), 1e-9);
  atol[f.dof[4]] = 1e3;
  ArkodeIntegrator integ(
      sys.stateSize(), [&](double t, const double* s, double* d) { sys.rhs(t, s, d, nullptr); }, is,
      atol);
  integ.setJacobian(FdJacobian::compute(sys, 0.0, y, nullptr));
  const double dt = 0.005;
  std::vector<double> t{0.0}, lat{y[f.dof[1]]};
  for (int n = 0; n < 4000; ++n) {  // 20 s = 100 m
    ASSERT_TRUE(integ.advance(n * dt, (n + 1) * dt, y));
    t.push_back((n + 1) * dt);
    lat.push_back(y[f.dof[1]]);
  }
  // Upward zero crossings and amplitudes between them.
  std::vector<double> up;
  double amp = 0.0;
  int amps = 0;
  double peak = 0.0;
  for (std::size_t k = 1; k < lat.size(); ++k) {
    peak = std::max(peak, std::fabs(lat[k]));
    if (lat[k - 1] < 0.0 && lat[k] >= 0.0) {
      up.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-lat[k - 1]) / (lat[k] - lat[k - 1]));
      if (up.size() > 1) {
        amp += peak;
        ++amps;
      }
      peak = 0.0;
    }
  }
  ASSERT_GE(up.size(), 3u) << "no oscillation";
  const double wavelength = speed * (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  const double amplitude_mm = 1e3 * amp / amps;
  const double conicity = wr->geometry().equivalentConicity(amplitude_mm);
  const auto centred = wr->geometry().solveRigid(0.0);
  const double b0 = 1e-3 * centred.leftContact().yContact_mm;
  const double klingel = 2.0 * std::acos(-1.0) * std::sqrt(r0 * b0 / conicity);
  std::printf("amplitude %.2f mm, conicity %.4f, b0 %.4f m: wavelength %.2f m, Klingel %.2f m\n",
              amplitude_mm, conicity, b0, wavelength, klingel);
  EXPECT_NEAR(wavelength, klingel, 0.05 * klingel);
}

}  // namespace
}  // namespace railcosim::dynamics::vehicle
