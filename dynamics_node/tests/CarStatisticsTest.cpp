// The streamed end-of-run indices (issue 12 item 7): against closed forms for sinusoids and
// against the whole-record functions of RideIndices.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "dynamics_node/core/vehicle/CarStatistics.hpp"
#include "dynamics_node/core/vehicle/SperlingWindows.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

const double kPi = std::acos(-1.0);

// A pure sine of amplitude a [cm/s²] at f gives one DFT line: W = 0.896 (a³ F(f)/f)^0.1
// (Sperling; F = 0.325 f² below 5.9 Hz, references.md). 0.1 m/s² at 1 Hz: 0.896·325^0.1 = 1.597.
// 25 s at 1 ms: two full 10 s windows and a 5 s remainder, each a whole number of periods.
TEST(SperlingWindows, SineGivesTheClosedForm) {
  SperlingWindows w(1e-3, CarStatistics::kSperlingWindow_s, RideIndices::Direction::Vertical);
  for (int i = 0; i < 25000; ++i) w.add(0.1 * std::sin(2 * kPi * 1.0 * i * 1e-3));
  EXPECT_NEAR(w.result(), 0.896 * std::pow(1000.0 * 0.325, 0.1), 1e-3);
}

// Shorter than one window: exactly the whole-record index (the paper runs' values stay as
// they were).
TEST(SperlingWindows, ShortRecordEqualsTheWholeRecordIndex) {
  std::vector<double> a;
  for (int i = 0; i < 6000; ++i) {
    const double t = i * 1e-3;
    a.push_back(0.05 * std::sin(2 * kPi * 0.7 * t) + 0.02 * std::sin(2 * kPi * 9.3 * t + 1.0));
  }
  SperlingWindows w(1e-3, CarStatistics::kSperlingWindow_s, RideIndices::Direction::Lateral);
  for (double x : a) w.add(x);
  EXPECT_EQ(w.result(), RideIndices::sperling(a, 1e-3, RideIndices::Direction::Lateral));
}

// Maxima, rms about the mean, Q/P, ΔP/P, the wheelset lateral force against Prud'homme
// (10 kN + P0/3) and the minimum wheel load, for known signals.
TEST(CarStatistics, IndicesOfKnownSignals) {
  std::array<double, 8> p0;
  p0.fill(65000.0);
  CarStatistics s("car", 1e-3, p0, 100.0);
  for (int i = 0; i < 4000; ++i) {
    const double ph = 2 * kPi * 2.0 * i * 1e-3;  // 2 Hz, 8 full periods
    CarStatistics::Sample x;
    x.floorAz_m_s2 = {0.0, 0.2 + 0.1 * std::sin(ph), 0.0};
    x.floorAy_m_s2 = {0.0, 0.05 * std::cos(ph), 0.0};
    x.bodyZ_m = -0.004 * std::sin(ph);
    x.bodyY_m = 0.002;
    x.vertical_N.fill(65000.0);
    x.vertical_N[3] = 65000.0 - 20000.0 * std::sin(ph);  // ws2 right
    x.lateral_N.fill(0.0);
    x.lateral_N[2] = 15000.0 * std::sin(ph);  // ws2: H = 15 + 9 kN at the peak
    x.lateral_N[3] = 9000.0 * std::sin(ph);
    s.add(x);
  }
  const CarSummary r = s.summary();
  EXPECT_NEAR(r.maxAbsVerticalAcc_m_s2, 0.3, 1e-6);
  EXPECT_NEAR(r.rmsVerticalAcc_m_s2, 0.1 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(r.maxAbsLateralAcc_m_s2, 0.05, 1e-6);
  EXPECT_NEAR(r.maxAbsVerticalDisp_m, 0.004, 1e-8);
  EXPECT_NEAR(r.maxAbsLateralDisp_m, 0.002, 1e-12);
  EXPECT_NEAR(r.maxUnloadingRatio, 20000.0 / 65000.0, 1e-6);
  EXPECT_NEAR(r.minWheelLoad_N, 45000.0, 1e-3);
  EXPECT_NEAR(r.maxDerailmentQuotient, 15000.0 / 65000.0, 1e-3);  // ws2 left, P = 65 kN
  EXPECT_NEAR(r.maxWheelsetLateralForce_N, 24000.0, 1e-2);
  EXPECT_DOUBLE_EQ(r.wheelsetLateralLimit_N, 10000.0 + 130000.0 / 3.0);
  EXPECT_TRUE(r.bogieStability[0].stable);
}

}  // namespace
}  // namespace railcosim::dynamics::vehicle
