// Wheel–rail contact geometry of S1002 on 60E1 (references.md; EN 15302 for the conicity).
#include "dynamics_node/core/contact/ContactGeometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "dynamics_node/core/profiles/PointProfile.hpp"
#include "dynamics_node/core/profiles/Rail60E1.hpp"
#include "dynamics_node/core/profiles/S1002Wheel.hpp"

namespace railcosim::dynamics::contact {

namespace {

struct S1002On60E1 : ::testing::Test {
  profiles::S1002Wheel wheel;
  profiles::Rail60E1 rail;
  WheelsetTrackParams params;  // 1435 gauge, 1360 flange back, r0 460, 1:40
  ContactGeometry geom{wheel, rail, wheel, rail, params};
};

}  // namespace

// A centred wheelset touches both rails symmetrically: no roll, Δr = 0.
TEST_F(S1002On60E1, CentredIsSymmetric) {
  const auto rc = geom.solveRigid(0.0);
  EXPECT_NEAR(rc.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(rc.deltaR_mm(), 0.0, 1e-9);
  EXPECT_NEAR(rc.leftContact().gamma_rad, rc.rightContact().gamma_rad, 1e-9);
  EXPECT_NEAR(rc.leftContact().sWheel_mm, rc.rightContact().sWheel_mm, 1e-6);
  // Tread contact near the taping line and near the top of the rail, at about the 1:40 angle.
  EXPECT_LT(std::fabs(rc.leftContact().sWheel_mm), 10.0);
  EXPECT_LT(std::fabs(rc.leftContact().sRail_mm), 5.0);
  EXPECT_NEAR(rc.leftContact().gamma_rad, 1.0 / 40.0, 0.01);
}

// Mirror symmetry of the pair: Δr(−y) = −Δr(y), roll(−y) = −roll(y).
TEST_F(S1002On60E1, AntisymmetricInY) {
  for (double y : {0.7, 2.3, 4.1, 6.6, 9.0}) {
    const auto p = geom.solveRigid(y), m = geom.solveRigid(-y);
    EXPECT_NEAR(p.deltaR_mm(), -m.deltaR_mm(), 1e-7) << "y = " << y;
    EXPECT_NEAR(p.roll_rad, -m.roll_rad, 1e-10) << "y = " << y;
    EXPECT_NEAR(p.dz_mm, m.dz_mm, 1e-7) << "y = " << y;
  }
}

// Δr grows with y; the contact jumps from the tread (S ≈ −17) to the flange root (a rigid
// two-point contact), then sweeps over the R13 root, conformal with the rail's R13 gauge corner,
// onto the flank, where the contact angle is near the S1002 flange angle of 70° (flank slope
// 2.7475 → 70.0°).
TEST_F(S1002On60E1, DeltaRGrowsAndJumpsToFlange) {
  double prev = geom.solveRigid(0.0).deltaR_mm();
  double biggestStep = 0.0, yFirstFlank = 0.0, gammaFirstFlank = 0.0, yFirstFlangeSlot = 0.0;
  for (double y = 0.05; y <= 9.0 + 1e-9; y += 0.05) {
    const auto rc = geom.solveRigid(y);
    EXPECT_GE(rc.deltaR_mm(), prev - 1e-9) << "y = " << y;
    EXPECT_GT(rc.roll_rad, 0.0) << "left side rises when the wheelset moves left";
    biggestStep = std::max(biggestStep, rc.deltaR_mm() - prev);
    if (yFirstFlangeSlot == 0.0 && rc.primaryLeft == 1) yFirstFlangeSlot = y;
    if (yFirstFlank == 0.0 && rc.leftContact().gamma_rad > 1.0) {
      yFirstFlank = y;
      gammaFirstFlank = rc.leftContact().gamma_rad;
    }
    prev = rc.deltaR_mm();
  }
  EXPECT_GT(biggestStep, 5.0);  // onto the flank: several mm of rolling radius at once
  EXPECT_GT(yFirstFlangeSlot, 4.0);
  EXPECT_LT(yFirstFlangeSlot, 6.0);
  EXPECT_GT(yFirstFlank, yFirstFlangeSlot);
  EXPECT_LT(yFirstFlank, 7.0);
  EXPECT_GT(gammaFirstFlank * 180.0 / M_PI, 65.0);
  EXPECT_LT(gammaFirstFlank * 180.0 / M_PI, 70.5);
  EXPECT_EQ(geom.solveRigid(8.0).primaryRight, 0);  // the right wheel stays on its tread

  // Two-point contact: bisect the y where the left tread and flange slots touch together.
  auto diff = [&](double y) {
    const auto rc = geom.solveRigid(y);
    return rc.left.slot[1].clearance_mm - rc.left.slot[0].clearance_mm;
  };
  double lo = yFirstFlangeSlot - 0.05, hi = yFirstFlangeSlot;
  ASSERT_GT(diff(lo), 0.0);
  ASSERT_LT(diff(hi), 1e-12);
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (diff(mid) > 0.0 ? lo : hi) = mid;
  }
  const auto two = geom.solveRigid(0.5 * (lo + hi));
  EXPECT_EQ(two.pointsLeft, 2);
  EXPECT_TRUE(two.left.slot[0].active && two.left.slot[1].active);
  EXPECT_LT(two.left.slot[0].gamma_rad, 0.15);  // tread
  EXPECT_GT(two.left.slot[1].gamma_rad, 0.2);   // flange root
  EXPECT_LT(two.left.slot[0].sWheel_mm, -10.0);
  EXPECT_GT(two.left.slot[1].sWheel_mm, -32.0);
}

// The tread/flange split (S = −22) is never crossed by a contact point: every rigid contact
// over ±12 mm lies at least 3 mm away from it, so each slot keeps its own side.
TEST_F(S1002On60E1, SplitIsAwayFromContacts) {
  for (double y = -12.0; y <= 12.0 + 1e-9; y += 0.05) {
    const auto rc = geom.solveRigid(y);
    EXPECT_GT(std::fabs(rc.leftContact().sWheel_mm - params.flangeSplit_mm), 3.0) << y;
    EXPECT_GT(std::fabs(rc.rightContact().sWheel_mm - params.flangeSplit_mm), 3.0) << y;
  }
}

// Rail placement: without inclination the rail centre sits at gauge/2 + 35.98 mm (60E1 half-
// width 14 mm below the top).
TEST(ContactGeometryTest, GaugeMeasuredFourteenMillimetresBelowTop) {
  profiles::S1002Wheel wheel;
  profiles::Rail60E1 rail;
  WheelsetTrackParams p;
  p.inclination_rad = 0.0;
  const ContactGeometry g(wheel, rail, wheel, rail, p);
  EXPECT_NEAR(g.leftRailOffset_mm(), 717.5 + 35.98, 0.01);
  EXPECT_NEAR(g.rightRailOffset_mm(), 717.5 + 35.98, 0.01);
}

// Equivalent conicity of new S1002 / 60E1 1:40, gauge 1435, flange back 1360 at 3 mm amplitude:
// published values are about 0.1–0.2 (EN 15302 method; references.md). Computed: 0.179.
TEST_F(S1002On60E1, EquivalentConicityAtThreeMillimetres) {
  const double lambda = geom.equivalentConicity(3.0, 200);
  EXPECT_GT(lambda, 0.10);
  EXPECT_LT(lambda, 0.20);
}

// Harmonic conicity of a pure cone: a 1:20 conical wheel on a rail crown of radius 50 mm
// (no inclination). Contact on the wheel moves by y plus the roll terms: the wheel bottom moves
// by r0·φ and the rail contact by R·φ, so dΔr/dy = (2/20)(1 + (r0 + R) dφ/dy) and
// λe = 0.05 (1 + (r0 + R) dφ/dy) exactly for this linear Δr.
TEST(ContactGeometryTest, ConicalWheelGivesItsConeSlope) {
  std::vector<double> s, f, u, z;
  for (double x = -60.0; x <= 60.0 + 1e-9; x += 1.0) s.push_back(x), f.push_back(-x / 20.0);
  for (double x = -35.0; x <= 35.0 + 1e-9; x += 0.25) {
    u.push_back(x), z.push_back(-x * x / 100.0 - std::pow(x / 20.0, 8));
  }
  const profiles::PointProfile cone("cone", s, f), crown("crown", u, z);
  WheelsetTrackParams p;
  p.inclination_rad = 0.0;
  p.wheelSearchMin_mm = -60.0;
  const ContactGeometry g(cone, crown, cone, crown, p);
  const double dphidy = g.solveRigid(1.0).roll_rad / 1.0;  // per mm
  const double expected = 0.05 * (1.0 + (460.0 + 50.0) * dphidy);
  EXPECT_GT(expected, 0.0515);  // the roll term is 3.5 %, so the test sees it
  for (double amp : {1.0, 3.0, 6.0}) {
    EXPECT_NEAR(g.equivalentConicity(amp, 64), expected, 1e-4 * expected) << "amplitude " << amp;
  }
}

// The paper's pair at the CRH3 back-to-back distance (issue 12 item 3; docs/contact.md §3):
// S1002 on 60E1 1:40, gauge 1435, flange back 1353 mm (Table 1; taping-line span 1493 mm).
// (i) Two independent routes to the small-amplitude conicity agree: the harmonic (EN 15302)
// λe(0.5 mm) and half the slope of the rigid Δr(y) at the centre, dΔr/dy / 2, for a smooth Δr.
// (ii) The 3.5 mm inward shift of each taping line puts the centred contact on the field side of
// the taping line, where the S1002 tread is flatter (|F'| ≈ 0.009 at S = +11 mm, 0.034 at S = 0):
// λe(3 mm) < 0.03, below the 0.03–0.05 published as the least conicity for freedom from carbody
// hunting of such trains (Shock and Vibration 2021, art. 6509950), against 0.10–0.20 at 1360 mm.
// (iii) The flange root takes over between 3.5 and 4 mm: λe more than doubles there.
TEST(ContactGeometryTest, ConicityAtTheCrh3BackToBackDistance) {
  profiles::S1002Wheel wheel;
  profiles::Rail60E1 rail;
  WheelsetTrackParams p;
  p.flangeBack_mm = 1353.0;
  const ContactGeometry g(wheel, rail, wheel, rail, p);
  const double h = 0.1;  // [mm]
  const double slope = (g.solveRigid(h).deltaR_mm() - g.solveRigid(-h).deltaR_mm()) / (2.0 * h);
  const double harmonic = g.equivalentConicity(0.5, 200);
  std::printf(
      "1353 mm: dDr/dy/2 = %.5f, lambda_e(0.5) = %.5f, (3) = %.5f, (3.5) = %.5f, (4) = %.5f\n",
      0.5 * slope, harmonic, g.equivalentConicity(3.0, 200), g.equivalentConicity(3.5, 200),
      g.equivalentConicity(4.0, 200));
  EXPECT_NEAR(harmonic, 0.5 * slope, 0.02 * harmonic);
  const auto centred = g.solveRigid(0.0);
  EXPECT_GT(centred.leftContact().sWheel_mm, 5.0);  // field side of the taping line
  EXPECT_LT(g.equivalentConicity(3.0, 200), 0.03);
  EXPECT_GT(g.equivalentConicity(4.0, 200), 2.0 * g.equivalentConicity(3.5, 200));
}

}  // namespace railcosim::dynamics::contact
