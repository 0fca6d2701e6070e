// 60E1 / UIC60 rail head (EN 13674-1) from its arcs (the project's reference-data notes,
// references.md, "Rail 60E1").
#include "dynamics_node/core/profiles/Rail60E1.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace railcosim::dynamics::profiles {

// Published arc centres (±7.5005, −80.128) and (±23.016, −14.949): our centres follow from the
// tangent points and must agree to the published precision.
TEST(Rail60E1Test, ArcCentresMatchPublished) {
  const Rail60E1 r;
  EXPECT_NEAR(r.r80CentreS_mm(), 7.5005, 2e-3);
  EXPECT_NEAR(r.r80CentreZ_mm(), -80.128, 2e-3);
  EXPECT_NEAR(r.r13CentreS_mm(), 23.016, 2e-3);
  EXPECT_NEAR(r.r13CentreZ_mm(), -14.949, 2e-3);
  // R13 ends at |y| = 36.00, z = −14.30 where the 1:20 flank starts.
  EXPECT_NEAR(r.flankStartS_mm(), 36.00, 5e-3);
  EXPECT_NEAR(r.flankStartZ_mm(), -14.30, 5e-3);
}

// Half-width 14 mm below the top is 35.98 mm (the gauge measuring point).
TEST(Rail60E1Test, HalfWidth14mmBelowTop) {
  const Rail60E1 r;
  double lo = 30.0, hi = r.sMax_mm();
  for (int i = 0; i < 100; ++i) {  // bisection on z(s) = −14 (z falls with s here)
    const double mid = 0.5 * (lo + hi);
    (r.evaluate(mid).z_mm > -14.0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(0.5 * (lo + hi), 35.98, 0.01);
}

// Height and slope are continuous at every arc transition; the head is symmetric.
TEST(Rail60E1Test, ContinuousAndSymmetric) {
  const Rail60E1 r;
  for (double s : {10.228, 26.0265, r.flankStartS_mm()}) {
    const auto a = r.evaluate(s - 1e-9);
    const auto b = r.evaluate(s + 1e-9);
    EXPECT_NEAR(a.z_mm, b.z_mm, 1e-6) << "s = " << s;
    EXPECT_NEAR(a.dz, b.dz, 1e-6) << "s = " << s;
  }
  for (double s : {3.0, 15.0, 30.0, 36.5}) {
    EXPECT_DOUBLE_EQ(r.evaluate(s).z_mm, r.evaluate(-s).z_mm);
    EXPECT_DOUBLE_EQ(r.evaluate(s).dz, -r.evaluate(-s).dz);
  }
  EXPECT_DOUBLE_EQ(r.evaluate(0.0).z_mm, 0.0);
  EXPECT_NEAR(r.evaluate(5.0).d2z_mm, -1.0 / 300.0, 1e-5);  // crown radius 300 mm
}

}  // namespace railcosim::dynamics::profiles
