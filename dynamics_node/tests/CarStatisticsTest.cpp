// The streamed end-of-run indices (issue 12 item 7): against closed forms for sinusoids and
// against the whole-record functions of RideIndices.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "dynamics_node/core/vehicle/CarStatistics.hpp"
#include "dynamics_node/core/vehicle/RideIndices.hpp"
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

// The index from FFTW's lines equals the one from the direct DFT sum of its definition (the
// implementation before FFTW), within rounding: a record of odd, non-smooth length (7561 samples:
// FFTW's slowest kind), several tones off the DFT grid and an offset, both directions.
// Tolerance 1e-12 relative: the two sums differ only in the order of their roundings.
TEST(RideIndices, SperlingFromTheFftEqualsTheDirectDft) {
  const std::size_t n = 7561;
  const double dt = 1e-3;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    a[i] = 0.3 + 0.05 * std::sin(2 * kPi * 0.77 * t) + 0.02 * std::sin(2 * kPi * 9.31 * t + 1.0) +
           0.01 * std::cos(2 * kPi * 33.3 * t);
  }
  for (const auto dir : {RideIndices::Direction::Vertical, RideIndices::Direction::Lateral}) {
    double mean = 0.0;
    for (double x : a) mean += x / static_cast<double>(n);
    const double T = static_cast<double>(n) * dt;
    double sum = 0.0;
    for (std::size_t k = static_cast<std::size_t>(std::ceil(0.5 * T));
         k <= static_cast<std::size_t>(std::floor(40.0 * T)); ++k) {
      double re = 0.0, im = 0.0;
      const double w = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(n);
      for (std::size_t i = 0; i < n; ++i) {
        re += (a[i] - mean) * std::cos(w * static_cast<double>(i));
        im -= (a[i] - mean) * std::sin(w * static_cast<double>(i));
      }
      const double amp = 2.0 * std::hypot(re, im) / static_cast<double>(n) * 100.0;
      const double f = static_cast<double>(k) / T;
      const double F = dir == RideIndices::Direction::Vertical ? (f < 5.9    ? 0.325 * f * f
                                                                  : f < 20.0 ? 400.0 / (f * f)
                                                                             : 1.0)
                                                               : (f < 5.4    ? 0.8 * f * f
                                                                  : f < 26.0 ? 650.0 / (f * f)
                                                                             : 1.0);
      sum += amp * amp * amp * F / f;
    }
    const double direct = 0.896 * std::pow(sum, 0.1);
    EXPECT_NEAR(RideIndices::sperling(a, dt, dir), direct, 1e-12 * direct);
  }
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
