// The EN 14363 evaluation of the wheel–rail forces (docs/contact.md §10): the 20 Hz Butterworth
// low-pass against its closed-form magnitude, the 2 m sliding mean, and what the assessment
// makes of a P2-band unloading and of a short flange-contact Y/Q spike.
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"
#include "dynamics_node/core/vehicle/ButterworthLowPass.hpp"
#include "dynamics_node/core/vehicle/SafetyAssessment.hpp"
#include "dynamics_node/core/vehicle/SlidingMean.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

const double kPi = std::acos(-1.0);

// Magnitude of the order-4 Butterworth low-pass through the pre-warped bilinear transform:
// |H| = 1/sqrt(1 + (tan(π f dt)/tan(π fc dt))^8) (Oppenheim & Schafer §7.1).
double bilinearButterworth(double f, double fc, double dt, int order = 4) {
  const double r = std::tan(kPi * f * dt) / std::tan(kPi * fc * dt);
  return 1.0 / std::sqrt(1.0 + std::pow(r, 2 * order));
}

// Steady-state amplitude of the filtered sine: least-squares fit of a sin + b cos over the last
// whole number of periods (after 3 s of settling).
double filteredAmplitude(double f, double fc, double dt, int order = 4) {
  ButterworthLowPass lp(fc, dt, order);
  const int settle = static_cast<int>(std::lround(3.0 / dt));
  const int periods = static_cast<int>(std::lround(1.0 / dt));  // 1 s of samples
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (int i = 0; i < settle + periods; ++i) {
    const double ph = 2.0 * kPi * f * i * dt;
    const double y = lp.add(std::sin(ph));
    if (i < settle) continue;
    const double s = std::sin(ph), c = std::cos(ph);
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += y * s;
    yc += y * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return std::hypot(a, b);
}

TEST(ButterworthLowPass, MagnitudeIsTheBilinearButterworthOfOrderFour) {
  const double dt = 1e-3, fc = 20.0;
  for (double f : {2.0, 10.0, 20.0, 30.0, 50.0, 100.0}) {  // whole periods in 1 s
    const double expected = bilinearButterworth(f, fc, dt);
    EXPECT_NEAR(filteredAmplitude(f, fc, dt), expected, 1e-6 + 1e-4 * expected) << f << " Hz";
  }
  EXPECT_NEAR(bilinearButterworth(20.0, 20.0, 1e-3), 1.0 / std::sqrt(2.0), 1e-12);  // -3 dB
  // The P2 band of the slab-track wheel loads (50 Hz) is cut to 2.5 %: 1/sqrt(1 + 2.5176^8).
  EXPECT_NEAR(bilinearButterworth(50.0, 20.0, 1e-3), 0.02489, 5e-5);
}

// Order 2, as the 10 Hz bogie-frame filter of LateralStabilityMonitor uses it.
TEST(ButterworthLowPass, MagnitudeOfOrderTwoIsTheBilinearButterworth) {
  const double dt = 1e-3, fc = 10.0;
  for (double f : {2.0, 10.0, 20.0, 50.0}) {
    const double expected = bilinearButterworth(f, fc, dt, 2);
    EXPECT_NEAR(filteredAmplitude(f, fc, dt, 2), expected, 1e-6 + 1e-4 * expected) << f << " Hz";
  }
  EXPECT_THROW(ButterworthLowPass(10.0, 1e-3, 3), std::invalid_argument);
  EXPECT_FALSE(ButterworthLowPass::applies(10.0, 0.05));
  EXPECT_TRUE(ButterworthLowPass::applies(10.0, 0.049));
}

TEST(ButterworthLowPass, StartsInTheSteadyStateOfTheFirstSample) {
  ButterworthLowPass lp(20.0, 1e-3);
  for (int i = 0; i < 200; ++i) EXPECT_NEAR(lp.add(65000.0), 65000.0, 1e-8);
}

TEST(ButterworthLowPass, RefusesACutOffAtOrAboveNyquist) {
  EXPECT_THROW(ButterworthLowPass(20.0, 0.025), std::invalid_argument);
  EXPECT_THROW(ButterworthLowPass(0.0, 1e-3), std::invalid_argument);
}

TEST(SlidingMean, MeanOfTheLastNSamples) {
  SlidingMean m(4);
  EXPECT_FALSE(m.add(1.0));
  m.add(2.0);
  m.add(3.0);
  EXPECT_TRUE(m.add(4.0));
  EXPECT_DOUBLE_EQ(m.mean(), 2.5);
  m.add(10.0);  // window 2, 3, 4, 10
  EXPECT_DOUBLE_EQ(m.mean(), 4.75);
  // Long run: the sum is refreshed from the window, no drift.
  SlidingMean n(20);
  for (int i = 0; i < 1000000; ++i) n.add(0.1 * (i % 7) + 1e6);
  double expected = 0.0;
  for (int i = 1000000 - 20; i < 1000000; ++i) expected += 0.1 * (i % 7) + 1e6;
  EXPECT_NEAR(n.mean(), expected / 20.0, 1e-9);
}

std::array<double, 8> filled(double v) {
  std::array<double, 8> a;
  a.fill(v);
  return a;
}

// At 100 m/s and 1 ms the 2 m window holds 20 samples.
TEST(SafetyAssessment, WindowIsTwoMetresOfTrack) {
  EXPECT_EQ(SafetyAssessment(1e-3, 100.0, filled(65e3)).windowSamples(), 20u);
  EXPECT_EQ(SafetyAssessment(1e-3, 50.0, filled(65e3)).windowSamples(), 40u);
}

// A speed change (the critical-speed run lowers the speed step by step) gives the windows the
// length of the new speed: 20 samples at 100 m/s, 40 after setSpeed(50 m/s); the 3 ms flange
// spike of the test below then averages to 1.0·3/40 = 0.075, not 0.15 (tolerance 0.015: the
// 20 Hz filter spreads the 3 ms spike, as in that test; it keeps 0.15 out by a factor of 5).
TEST(SafetyAssessment, ASpeedChangeGivesTheWindowTheNewLength) {
  const double dt = 1e-3, q0 = 65e3;
  SafetyAssessment a(dt, 100.0, filled(q0));
  a.setSpeed(50.0);
  EXPECT_EQ(a.windowSamples(), 40u);
  for (int i = 0; i < 1000; ++i) {
    auto y = filled(0.0);
    if (i >= 500 && i < 503) y[0] = q0;
    a.add(y, filled(q0));
  }
  EXPECT_NEAR(a.result().derailmentQuotient2m, 0.075, 0.015);
}

// A 50 Hz P2 swing of ±40 % of the static load (raw ΔP/P = 0.4) is cut by the 20 Hz filter to
// 0.4·|H(50 Hz)| = 0.00996; a 5 Hz swing of the same size passes (|H(5 Hz)| = 0.99998). The
// raw unloading of the same signal is 0.4.
TEST(SafetyAssessment, UnloadingIsAssessedOnTheTwentyHertzWheelLoad) {
  const double dt = 1e-3, q0 = 65e3;
  for (double f : {50.0, 5.0}) {
    SafetyAssessment a(dt, 100.0, filled(q0));
    for (int i = 0; i < 4000; ++i) {
      // Faded in over 0.5 s (as the model fades in its irregularities): no start-up transient.
      const double t = i * dt;
      const double fade = t < 0.5 ? std::pow(std::sin(kPi * t), 2) : 1.0;
      auto q = filled(q0);
      q[5] = q0 * (1.0 - 0.4 * fade * std::sin(2.0 * kPi * f * t));
      a.add(filled(0.0), q);
    }
    const double expected = 0.4 * bilinearButterworth(f, 20.0, dt);
    EXPECT_NEAR(a.result().unloadingRatio, expected, 0.02 * expected + 1e-4) << f << " Hz";
    EXPECT_NEAR(a.result().minWheelLoad_N, q0 * (1.0 - expected), 0.02 * q0 * expected + 10.0);
  }
}

// A flange contact: Y/Q = 1.0 for 3 ms (0.3 m of travel), 0 elsewhere, Q constant. Filtered at
// 20 Hz the spike keeps its area (unit DC gain), and the 2 m mean of that area is
// 1.0·3/20 = 0.15; the instantaneous quotient would say 1.0.
TEST(SafetyAssessment, ShortFlangeSpikeIsAveragedOverTwoMetres) {
  const double dt = 1e-3, q0 = 65e3;
  SafetyAssessment a(dt, 100.0, filled(q0));
  for (int i = 0; i < 1000; ++i) {
    auto y = filled(0.0);
    if (i >= 500 && i < 503) y[0] = q0;  // Y = Q on ws1 left
    a.add(y, filled(q0));
  }
  EXPECT_NEAR(a.result().derailmentQuotient2m, 0.15, 0.03);
  // ΣY of ws1: the same spike in newtons, 65 kN·3/20 = 9.75 kN (within the filter's spread).
  EXPECT_NEAR(a.result().wheelsetLateralForce2m_N, 9750.0, 2000.0);
  // A sustained Y/Q of 0.5 is assessed as 0.5.
  SafetyAssessment b(dt, 100.0, filled(q0));
  for (int i = 0; i < 1000; ++i) {
    auto y = filled(0.0);
    y[2] = 0.5 * q0;
    b.add(y, filled(q0));
  }
  EXPECT_NEAR(b.result().derailmentQuotient2m, 0.5, 1e-9);
  EXPECT_NEAR(b.result().wheelsetLateralForce2m_N, 0.5 * q0, 1e-6);
}

// Restart: the saved state continues bit for bit.
TEST(SafetyAssessment, SaveAndRestoreContinueBitForBit) {
  const double dt = 1e-3, q0 = 65e3;
  auto sample = [&](int i, std::array<double, 8>& y, std::array<double, 8>& q) {
    y = filled(3e3 * std::sin(0.37 * i));
    q = filled(q0 * (1.0 - 0.3 * std::sin(0.11 * i)));
  };
  SafetyAssessment whole(dt, 100.0, filled(q0)), first(dt, 100.0, filled(q0));
  std::array<double, 8> y, q;
  for (int i = 0; i < 700; ++i) {
    sample(i, y, q);
    whole.add(y, q);
    first.add(y, q);
  }
  core::StateWriter w("tag", 7);
  first.saveState(w, "a");
  core::StateReader r(w.bytes(), "test", "tag", 7);
  SafetyAssessment second(dt, 100.0, filled(q0));
  second.restoreState(r, "a");
  for (int i = 700; i < 1500; ++i) {
    sample(i, y, q);
    whole.add(y, q);
    second.add(y, q);
  }
  EXPECT_EQ(whole.result().derailmentQuotient2m, second.result().derailmentQuotient2m);
  EXPECT_EQ(whole.result().unloadingRatio, second.result().unloadingRatio);
  EXPECT_EQ(whole.result().wheelsetLateralForce2m_N, second.result().wheelsetLateralForce2m_N);
}

}  // namespace
}  // namespace railcosim::dynamics::vehicle
