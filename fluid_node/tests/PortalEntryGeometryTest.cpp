// The smeared area law of the 3D portal entry (PortalEntryGeometry; docs/fluid.md §1 "Portal
// entry"): the portal potential's limits, volume conservation, and the consistency of areas,
// volumes and rates that the finite-volume geometry relies on. The wave it produces is checked
// against Howe's theory in TunnelWaveTest.EntryWaveRiseMatchesHowesIntegralWithItsKernel.
#include "fluid_node/core/PortalEntryGeometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fluid_node/core/TrainGeometry.hpp"

namespace railcosim::fluid::core {
namespace {

TrainSpec mk1Train() {  // Patchway Mk I consist (docs/fluid.md §7): blunt 2 m nose, 1 m tail
  TrainSpec t;
  t.speed_m_s = 34.7;
  t.area_m2 = 8.2;
  t.perimeter_m = 9.83;
  t.nose_length_m = 2.0;
  t.tail_length_m = 1.0;
  t.cars = {{"loco", 40.6}, {"coaches", 59.7}};
  return t;
}

constexpr double kTunnelArea = 22.61, kTunnelLength = 1140.0;

// ∂φ*/∂z of an unflanged circular portal: outside, the far field of the tunnel's unit flux
// radiating into the whole space, R²/(4z²) (a point source of strength A = πR² has axial velocity
// A/(4πz²)); inside, 1 − R²/(4z²) → 1 (Howe 1998: φ* → x + ℓ'); ½ at the image point.
TEST(PortalEntryGeometryTest, PortalPotentialHasTheUnflangedLimits) {
  const double r = 2.68;
  for (double z : {10.0 * r, 20.0 * r, 40.0 * r}) {
    const double far = r * r / (4.0 * z * z);
    EXPECT_NEAR(PortalEntryGeometry::potentialSlope(-z, r), far, 0.01 * far) << z;
    EXPECT_NEAR(1.0 - PortalEntryGeometry::potentialSlope(z, r), far, 0.01 * far) << z;
  }
  EXPECT_DOUBLE_EQ(PortalEntryGeometry::potentialSlope(0.0, r), 0.5);
}

// The smeared law keeps the train's volume (a volume change would be an interior source) and
// equals the train's own law when the blend is off.
TEST(PortalEntryGeometryTest, SmearingKeepsTheVolumeAndTheOwnLawWhenOff) {
  const TrainSpec tr = mk1Train();
  const PortalEntryGeometry e(tr, kTunnelArea, kTunnelLength);
  const TrainGeometry g(tr);
  EXPECT_NEAR(e.radius_m(), std::sqrt(kTunnelArea / 3.14159265358979), 1e-12);
  const double total =
      tr.area_m2 * (tr.length_m() - 0.5 * tr.nose_length_m - 0.5 * tr.tail_length_m);
  PortalEntryGeometry::Blend on;
  on.nose = on.tail = 1.0;
  const double beyond = tr.length_m() + e.support_m() + 1.0;
  EXPECT_NEAR(e.cumulativeVolume(beyond, on), total, 1e-6 * total);
  const PortalEntryGeometry::Blend off;
  for (double s : {-1.0, 0.3, 1.0, 1.9, 50.0, 99.5, 100.0, 101.0}) {
    EXPECT_NEAR(e.cumulativeVolume(s, off), g.cumulativeVolume(s), 1e-12 * total) << s;
    EXPECT_NEAR(e.area(s, off), g.area(s), 1e-12) << s;
  }
  for (double s = -e.support_m() - 1.0; s < beyond; s += 0.37) {
    EXPECT_LE(e.area(s, on), tr.area_m2 + 1e-12) << s;
    EXPECT_GE(e.area(s, on), 0.0) << s;
  }
  // The smeared nose is felt a support ahead of the tip and reaches full section a support
  // behind the nose.
  EXPECT_GT(e.area(-0.5 * e.support_m(), on), 0.0);
  EXPECT_DOUBLE_EQ(e.area(tr.nose_length_m + e.support_m() + 0.1, on), tr.area_m2);
}

// The finite-volume geometry needs a = d/ds ∫a and the reshaping rate = ∂/∂t ∫a through the
// blend (central differences, exact to their truncation error).
TEST(PortalEntryGeometryTest, AreaVolumeAndRatesAreConsistent) {
  const TrainSpec tr = mk1Train();
  const PortalEntryGeometry e(tr, kTunnelArea, kTunnelLength);
  PortalEntryGeometry::Blend half;
  half.nose = 0.6;
  half.tail = 0.3;
  for (double s = -8.0; s < 110.0; s += 0.731) {
    const double h = 1e-4;
    const double slope =
        (e.cumulativeVolume(s + h, half) - e.cumulativeVolume(s - h, half)) / (2 * h);
    EXPECT_NEAR(slope, e.area(s, half), 1e-5 * tr.area_m2) << s;
  }
  // Blend over the nose positions: 1 near the portals, 0 deep inside, fading in between.
  const double u = tr.speed_m_s;
  EXPECT_DOUBLE_EQ(e.blend(-5.0, u).nose, 1.0);
  EXPECT_DOUBLE_EQ(e.blend(e.fullDepth_m(), u).nose, 1.0);
  EXPECT_DOUBLE_EQ(e.blend(0.5 * kTunnelLength, u).nose, 0.0);
  EXPECT_DOUBLE_EQ(e.blend(kTunnelLength - 1.0, u).nose, 1.0);
  const double mid = e.fullDepth_m() + 0.5 * e.fadeLength_m();
  EXPECT_NEAR(e.blend(mid, u).nose, 0.5, 1e-12);
  for (double x : {mid, 200.0 + tr.length_m() + mid, kTunnelLength - mid}) {
    const double dt = 1e-5;
    const auto b = e.blend(x, u);
    for (double s : {-3.0, 1.0, 2.5, 6.0, 98.0, 100.5, 104.0}) {
      const double rate = (e.cumulativeVolume(s, e.blend(x + u * dt, u)) -
                           e.cumulativeVolume(s, e.blend(x - u * dt, u))) /
                          (2 * dt);
      EXPECT_NEAR(e.reshapeRate(s, b), rate, 1e-5 * tr.area_m2 * u) << x << " " << s;
    }
  }
}

}  // namespace
}  // namespace railcosim::fluid::core
