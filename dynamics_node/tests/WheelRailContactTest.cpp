// Wheel–rail force assembly: table + Hertz + creep, checked against direct Hertz (Johnson
// 1985 §4.2) and Kalker's linear theory (Kalker 1990) on S1002 / 60E1 1:40.
#include "dynamics_node/core/contact/WheelRailContact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "dynamics_node/core/contact/LinearCreep.hpp"
#include "dynamics_node/core/profiles/Rail60E1.hpp"
#include "dynamics_node/core/profiles/S1002Wheel.hpp"

namespace railcosim::dynamics::contact {

namespace {

class WheelRailContactTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    wheel = std::make_unique<profiles::S1002Wheel>();
    rail = std::make_unique<profiles::Rail60E1>();
    geom = std::make_unique<ContactGeometry>(*wheel, *rail, *wheel, *rail, WheelsetTrackParams{});
    ContactTableGrid grid;
    grid.yMax_mm = 12.0;  // wheel-bottom coordinate y + r0 sin(roll) reaches ~10 mm at 7 mm
    grid.rollMax_rad = 0.01;
    grid.rollNodes = 11;
    table = std::make_unique<ContactTable>(*geom, ElasticMaterial{}, grid);
  }
  static void TearDownTestSuite() {
    table.reset();
    geom.reset();
    rail.reset();
    wheel.reset();
  }
  // Wheelset height (relative to the rigid-contact height) at which one wheel carries load_N.
  static double zForLoad(const WheelRailContact& c, Side side, WheelPose pose, double load_N) {
    double lo = -1e-3, hi = 1e-3;
    for (int i = 0; i < 200; ++i) {
      pose.zRel_m = 0.5 * (lo + hi);
      (c.evaluate(side, pose).force_N.z() > load_N ? lo : hi) = pose.zRel_m;
    }
    return 0.5 * (lo + hi);
  }
  static std::unique_ptr<profiles::S1002Wheel> wheel;
  static std::unique_ptr<profiles::Rail60E1> rail;
  static std::unique_ptr<ContactGeometry> geom;
  static std::unique_ptr<ContactTable> table;
};
std::unique_ptr<profiles::S1002Wheel> WheelRailContactTest::wheel;
std::unique_ptr<profiles::Rail60E1> WheelRailContactTest::rail;
std::unique_ptr<ContactGeometry> WheelRailContactTest::geom;
std::unique_ptr<ContactTable> WheelRailContactTest::table;

WheelPose rolling(double V) {
  WheelPose p;
  p.speed_mps = V;
  p.velocity_mps = Eigen::Vector3d(V, 0, 0);
  p.angularVelocity_rps = Eigen::Vector3d(0, V / 0.46, 0);
  return p;
}

}  // namespace

// A centred wheelset loaded with 70 kN per wheel: the normal approach equals Hertz's δ for the
// table's curvature sums, both wheels carry the same load, and the lateral normal-force
// components cancel.
TEST_F(WheelRailContactTest, CentredStaticLoadMatchesHertz) {
  const WheelRailContact c(*table, ContactForceParams{});
  WheelPose pose = rolling(30.0);
  // Spin speed for zero longitudinal creep at the centred rolling radius (not r0 exactly).
  std::array<SlotState, 2> st;
  table->lookup(Side::Left, 0.0, 0.0, st);
  pose.angularVelocity_rps.y() = 30.0 / st[0].radius_m;
  pose.zRel_m = zForLoad(c, Side::Left, pose, 7e4);
  const auto L = c.evaluate(Side::Left, pose), R = c.evaluate(Side::Right, pose);
  EXPECT_NEAR(L.force_N.z(), 7e4, 1.0);
  EXPECT_NEAR(R.force_N.z(), L.force_N.z(), 1e-6 * 7e4);
  EXPECT_NEAR(L.force_N.y() + R.force_N.y(), 0.0, 1e-6 * 7e4);
  const auto& s = L.slot[0];
  ASSERT_TRUE(s.inContact);
  const auto h = HertzContact::solve(st[0].curvatureSumA_1pm, st[0].curvatureSumB_1pm, s.normal_N,
                                     ElasticMaterial{}.contactModulus_Pa());
  EXPECT_NEAR(s.penetration_m / h.delta_m, 1.0, 1e-9);
  EXPECT_NEAR(s.a_m / h.a_m, 1.0, 1e-9);
  // Pure rolling: only spin creep, so the longitudinal creep force is zero.
  EXPECT_NEAR(s.tangential.fx_N, 0.0, 1e-3);
  // Plausible patch for a new S1002/60E1 tread: semi-axes of a few mm.
  EXPECT_GT(s.a_m, 3e-3);
  EXPECT_LT(s.a_m, 9e-3);
}

// A lateral sliding velocity gives lateral creep forces against it; with the linear law the
// increment equals Kalker's −G ab C22 η per wheel, projected through the contact angle
// (η = ẏ cos γ / V, lateral share cos γ).
TEST_F(WheelRailContactTest, LateralCreepOpposesSlidingAndIsLinearWhenSmall) {
  ContactForceParams prm;
  prm.model = CreepModel::Linear;
  const WheelRailContact c(*table, prm);
  WheelPose pose = rolling(30.0);
  pose.zRel_m = zForLoad(c, Side::Left, pose, 7e4);
  const WheelPose still = pose;
  pose.velocity_mps.y() = 30.0 * 2e-5;  // η = 2e-5
  const auto L = c.evaluate(Side::Left, pose), R = c.evaluate(Side::Right, pose);
  const auto L0 = c.evaluate(Side::Left, still), R0 = c.evaluate(Side::Right, still);
  const double dFy = (L.force_N.y() + R.force_N.y()) - (L0.force_N.y() + R0.force_N.y());
  EXPECT_LT(dFy, 0.0);
  const auto& s = L.slot[0];
  CreepInput in;
  in.a_m = s.a_m;
  in.b_m = s.b_m;
  in.shearModulus_Pa = ElasticMaterial{}.shearModulus_Pa();
  in.poisson = 0.3;
  in.eta = 2e-5 * std::cos(s.gamma_rad);
  const double perWheel = LinearCreep::forces(in).fy_N * std::cos(s.gamma_rad);
  EXPECT_NEAR(dFy / (2.0 * perWheel), 1.0, 1e-3);
}

// Flange contact: pushed 7 mm to the left at the rigid roll, the left wheel touches with its
// flange (contact angle > 1 rad) and the net lateral force of the normal loads pushes the
// wheelset back to the right.
TEST_F(WheelRailContactTest, FlangeContactPushesBack) {
  const WheelRailContact c(*table, ContactForceParams{});
  const auto rc = geom->solveRigid(7.0);
  WheelPose pose = rolling(30.0);
  pose.yRel_m = 7e-3;
  pose.roll_rad = rc.roll_rad;
  pose.zRel_m = rc.dz_mm * 1e-3 - 2e-5;
  const auto L = c.evaluate(Side::Left, pose), R = c.evaluate(Side::Right, pose);
  ASSERT_TRUE(L.slot[1].inContact);
  EXPECT_GT(L.slot[1].gamma_rad, 1.0);
  EXPECT_LT(L.force_N.y(), -0.5 * L.force_N.z());  // steep flange: lateral > half the vertical
  EXPECT_LT(L.force_N.y() + R.force_N.y(), 0.0);
}

}  // namespace railcosim::dynamics::contact
