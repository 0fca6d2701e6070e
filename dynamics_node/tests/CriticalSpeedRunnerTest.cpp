// Nonlinear critical speed by the ramp method (issue 12 item 4; docs/vehicle.md §6.2) against
// the linear analysis of the same model: a hunting limit cycle started above the linear
// critical speed V_L must die out at or below V_L — at V_L for a supercritical Hopf bifurcation,
// below it for a subcritical one (Polach 2006, VSD 44 suppl.; True 1999, VSD 31) — and never
// above it. One car, 1360 mm flange back (λe ≈ 0.18 at 3 mm), whose only unstable modes are
// bogie hunting, so the limit cycle dies out within the ramp.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "dynamics_node/app/CriticalSpeedRunner.hpp"
#include "dynamics_node/core/vehicle/ModalAnalysis.hpp"
#include "dynamics_node/core/vehicle/TrainDynamicsModel.hpp"
#include "dynamics_node/tests/VehicleTestSupport.hpp"

namespace railcosim::dynamics::app {
namespace {

using namespace vehicle;

double leastDamping(const config::DynamicsCase& dc, double speed_mps) {
  TrainSpec spec = dc.train;
  spec.speed_mps = speed_mps;
  TrainDynamicsModel m(spec, std::make_shared<const WheelRailSetup>(spec.wheelRail), nullptr,
                       dc.settings);
  double zeta = 1e9;
  for (const Mode& mode : ModalAnalysis::compute(m.system(), m.layout(), m.equilibriumJacobian())) {
    if (mode.frequency_Hz < 30.0) zeta = std::min(zeta, mode.dampingRatio);
  }
  return zeta;
}

TEST(CriticalSpeedRunner, LimitCycleDiesOutAtOrBelowTheLinearCriticalSpeed) {
  config::DynamicsCase dc = test::paperCase();
  dc.train.cars.resize(1);
  dc.train.wheelRail.flangeBack_mm = 1360.0;
  // Linear critical speed by bisection (least damping ratio below 30 Hz changes sign).
  double lo = 150.0 / 3.6, hi = 300.0 / 3.6;
  ASSERT_GT(leastDamping(dc, lo), 0.0);
  ASSERT_LT(leastDamping(dc, hi), 0.0);
  for (int k = 0; k < 6; ++k) {
    const double mid = 0.5 * (lo + hi);
    (leastDamping(dc, mid) > 0.0 ? lo : hi) = mid;
  }
  const double linear_kmh = 1.8 * (lo + hi);

  app::CriticalSpeedSettings s;
  s.startSpeed_kmh = linear_kmh + 40.0;
  s.endSpeed_kmh = linear_kmh - 80.0;
  s.deceleration_m_s2 = 2.0;
  s.disturbance_mm = 0.5;  // small: the growth to the limit cycle is the linear instability's
  s.transient_s = 1.0;
  const app::CriticalSpeedResult r = app::runCriticalSpeed(dc, s, "");
  std::printf("linear critical speed %.1f km/h, nonlinear (ramp, limit cycle dies out) %.1f km/h\n",
              linear_kmh, r.criticalSpeed_kmh);
  EXPECT_TRUE(r.limitCycleAtStart);
  EXPECT_TRUE(r.diedOut);
  // The ramp lags by the decay time of the last cycles: 2 m/s² × ~1 s ≈ 7 km/h.
  EXPECT_LE(r.criticalSpeed_kmh, linear_kmh + 10.0);
  EXPECT_GT(r.criticalSpeed_kmh, s.endSpeed_kmh);
  // The limit cycle of bogie hunting at this conicity reaches the flange root (≈ 4–6 mm).
  double peak = 0.0;
  for (const auto& w : r.windows) peak = std::max(peak, w.wheelsetAmplitude_mm);
  EXPECT_GT(peak, 3.0);
}

TEST(CriticalSpeedRunner, RejectsAnInvertedRamp) {
  app::CriticalSpeedSettings s;
  s.startSpeed_kmh = 200.0;
  s.endSpeed_kmh = 300.0;
  EXPECT_THROW(app::runCriticalSpeed(test::paperCase(), s, ""), std::invalid_argument);
}

}  // namespace
}  // namespace railcosim::dynamics::app
