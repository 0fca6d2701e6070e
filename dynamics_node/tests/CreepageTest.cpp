// Creepages from wheelset kinematics against the classical linearised expressions
// (e.g. Iwnicki (ed.), Handbook of Railway Vehicle Dynamics 2006, ch. 7; Wickens 2003).
#include "dynamics_node/core/contact/Creepage.hpp"

#include <gtest/gtest.h>

#include <cmath>

using Eigen::Vector3d;

namespace railcosim::dynamics::contact {

// Pure rolling of a centred wheelset: no longitudinal or lateral creep, spin −sinγ/r0 on the
// left wheel and +sinγ/r0 on the right (normal tilted towards the track centre).
TEST(CreepageTest, PureRollingHasOnlyConicitySpin) {
  const double V = 50.0, r0 = 0.46, b = 0.75, g = 0.05;
  const Vector3d v(V, 0, 0), w(0, V / r0, 0);
  const auto L = Creepage::compute(v, w, Vector3d(0, b, -r0), ContactAxes::make(g, 1), V);
  const auto R = Creepage::compute(v, w, Vector3d(0, -b, -r0), ContactAxes::make(g, -1), V);
  EXPECT_NEAR(L.xi, 0.0, 1e-15);
  EXPECT_NEAR(L.eta, 0.0, 1e-15);
  EXPECT_NEAR(L.phi_1pm, -std::sin(g) / r0, 1e-12);
  EXPECT_NEAR(R.phi_1pm, std::sin(g) / r0, 1e-12);
}

// Linearised kinematics: ξ_L = −Δr_L/r0 − b ψ̇/V, η = ẏ/V − ψ (for small γ).
TEST(CreepageTest, MatchesLinearisedWheelsetCreepages) {
  const double V = 50.0, r0 = 0.46, b = 0.75, rL = 0.462, psi = 2e-3, psid = 0.05, yd = 0.02;
  const double Om = V / r0;
  const Vector3d v(V, yd, 0);
  const Vector3d w(-Om * std::sin(psi), Om * std::cos(psi), psid);
  const auto L = Creepage::compute(v, w, Vector3d(0, b, -rL), ContactAxes::make(0.0, 1), V);
  EXPECT_NEAR(L.xi, -(rL - r0) / r0 - b * psid / V, 1e-5);
  EXPECT_NEAR(L.eta, yd / V - psi, 1e-5);
  EXPECT_NEAR(L.phi_1pm, psid / V, 1e-9);
}

}  // namespace railcosim::dynamics::contact
