// Contact tables: exact at the nodes, accurate and overshoot-free between them.
#include "dynamics_node/core/contact/ContactTable.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "dynamics_node/core/profiles/Rail60E1.hpp"
#include "dynamics_node/core/profiles/S1002Wheel.hpp"

namespace railcosim::dynamics::contact {

namespace {

class ContactTableTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    wheel = std::make_unique<profiles::S1002Wheel>();
    rail = std::make_unique<profiles::Rail60E1>();
    geom = std::make_unique<ContactGeometry>(*wheel, *rail, *wheel, *rail, WheelsetTrackParams{});
    ContactTableGrid grid;
    grid.yMax_mm = 10.0;
    grid.yStep_mm = 0.1;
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
  static std::unique_ptr<profiles::S1002Wheel> wheel;
  static std::unique_ptr<profiles::Rail60E1> rail;
  static std::unique_ptr<ContactGeometry> geom;
  static std::unique_ptr<ContactTable> table;
};
std::unique_ptr<profiles::S1002Wheel> ContactTableTest::wheel;
std::unique_ptr<profiles::Rail60E1> ContactTableTest::rail;
std::unique_ptr<ContactGeometry> ContactTableTest::geom;
std::unique_ptr<ContactTable> ContactTableTest::table;

}  // namespace

// At a node the table returns the geometry it was built from, for both sides (mirroring).
TEST_F(ContactTableTest, ExactAtNodes) {
  std::array<SlotState, 2> st;
  for (double y : {-6.0, -2.0, 0.0, 3.0, 7.0}) {
    const double roll = 0.0;  // nodes lie at y + r0 sin(roll) = k·step; roll 0 keeps y on them
    const auto L = geom->left(y, roll);
    const auto R = geom->right(y, roll);
    for (int k = 0; k < 2; ++k) {
      table->lookup(Side::Left, y * 1e-3, roll, st);
      EXPECT_NEAR(st[k].clearance_m * 1e3, L.slot[k].clearance_mm, 1e-9) << y;
      ASSERT_EQ(st[k].filled, L.slot[k].active) << y;  // boundary minima carry no force
      if (L.slot[k].active) {
        EXPECT_NEAR(st[k].gamma_rad, L.slot[k].gamma_rad, 1e-12) << y;
      }
      table->lookup(Side::Right, y * 1e-3, roll, st);
      EXPECT_NEAR(st[k].clearance_m * 1e3, R.slot[k].clearance_mm, 1e-9) << y;
      if (R.slot[k].active) {
        EXPECT_NEAR(st[k].radius_m * 1e3, R.slot[k].radius_mm, 1e-9) << y;
      }
    }
  }
}

// Between nodes on the tread (steps 0.1 mm, 0.002 rad) the interpolation error is far below
// the Hertz penetration (~0.1 mm): clearance within 1 µm (1 % of it), contact angle within
// 5e-4 rad. (At a contact-point jump the table blends the jump over one cell instead.)
TEST_F(ContactTableTest, AccurateBetweenNodes) {
  std::array<SlotState, 2> st;
  double worstClear = 0.0, worstGamma = 0.0;
  for (double y = -4.0; y <= -2.5; y += 0.0137) {
    for (double roll : {-0.0011, 0.0013, 0.0029}) {
      const auto g = geom->left(y, roll);
      table->lookup(Side::Left, y * 1e-3, roll, st);
      worstClear =
          std::max(worstClear, std::fabs(st[0].clearance_m * 1e3 - g.slot[0].clearance_mm));
      worstGamma = std::max(worstGamma, std::fabs(st[0].gamma_rad - g.slot[0].gamma_rad));
    }
  }
  EXPECT_LT(worstClear, 1e-3);
  EXPECT_LT(worstGamma, 5e-4);
}

// Monotone Hermite interpolation does not overshoot at the flange jump: every interpolated
// value lies between its two bracketing node values.
TEST_F(ContactTableTest, NoOvershootAtContactJumps) {
  std::array<SlotState, 2> st, lo, hi;
  for (double y = 4.0; y < 8.0; y += 0.0031) {
    const double y0 = std::floor(y * 10.0 + 1e-9) / 10.0;
    table->lookup(Side::Left, y * 1e-3, 0.0, st);
    table->lookup(Side::Left, y0 * 1e-3, 0.0, lo);
    table->lookup(Side::Left, (y0 + 0.1) * 1e-3, 0.0, hi);
    for (int k = 0; k < 2; ++k) {
      if (!st[k].filled || !lo[k].filled || !hi[k].filled) continue;
      const auto mn = std::min(lo[k].gamma_rad, hi[k].gamma_rad);
      const auto mx = std::max(lo[k].gamma_rad, hi[k].gamma_rad);
      EXPECT_GE(st[k].gamma_rad, mn - 1e-12) << y;
      EXPECT_LE(st[k].gamma_rad, mx + 1e-12) << y;
    }
  }
}

// The rigid solution of the geometry closes both gaps in the table as well.
TEST_F(ContactTableTest, RigidPoseClosesBothGaps) {
  std::array<SlotState, 2> L, R;
  for (double y : {-4.2, 1.7, 6.8}) {
    const auto rc = geom->solveRigid(y);
    table->lookup(Side::Left, y * 1e-3, rc.roll_rad, L);
    table->lookup(Side::Right, y * 1e-3, rc.roll_rad, R);
    const double gL = std::min(L[0].clearance_m, L[1].clearance_m) + rc.dz_mm * 1e-3;
    const double gR = std::min(R[0].clearance_m, R[1].clearance_m) + rc.dz_mm * 1e-3;
    EXPECT_NEAR(gL, 0.0, 1e-7) << y;  // 0.1 µm
    EXPECT_NEAR(gR, 0.0, 1e-7) << y;
  }
}

}  // namespace railcosim::dynamics::contact
