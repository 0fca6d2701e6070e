// DivergenceMonitor (CouplerSettings::DivergenceSettings, docs/case-format.md
// coupling.divergence): diverged on a non-finite residual, on a residual above growth_factor
// times the smallest of the step (strictly above), or after growth_iterations consecutive
// increases (the defaults 1e4 and 5), and not one sub-iteration before.
#include "coupler_node/core/DivergenceMonitor.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace railcosim::coupler::core {
namespace {

/// Feeds the residuals in turn; returns the index of the first that diverged, -1 if none did.
int firstDiverged(DivergenceMonitor& m, const std::vector<double>& residuals) {
  for (std::size_t k = 0; k < residuals.size(); ++k) {
    if (m.diverged(residuals[k])) return static_cast<int>(k);
  }
  return -1;
}

TEST(DivergenceMonitor, TheDefaultsAreAFactorOf1e4AndFiveIncreases) {
  const DivergenceSettings d;
  EXPECT_EQ(d.growthFactor, 1e4);
  EXPECT_EQ(d.growthIterations, 5);
}

TEST(DivergenceMonitor, FiresAtTheFifthConsecutiveIncreaseNotTheFourth) {
  DivergenceMonitor m(DivergenceSettings{});
  m.beginStep();
  // 1 -> 2 -> ... -> 6: increases 1..5, all far below 1e4 times the smallest (1).
  EXPECT_EQ(firstDiverged(m, {1.0, 2.0, 3.0, 4.0, 5.0}), -1);
  EXPECT_TRUE(m.reason().empty());
  EXPECT_TRUE(m.diverged(6.0));
  EXPECT_EQ(m.reason(), "the residual grew in 5 consecutive sub-iterations (from 1 to 6)");
}

TEST(DivergenceMonitor, ADecreaseRestartsTheCountOfIncreases) {
  DivergenceMonitor m(DivergenceSettings{});
  m.beginStep();
  // Four increases, a decrease (count back to 0), then four more: never five in a row.
  EXPECT_EQ(firstDiverged(m, {1.0, 2.0, 3.0, 4.0, 5.0, 4.5, 5.0, 6.0, 7.0, 8.0}), -1);
  EXPECT_TRUE(m.diverged(9.0));  // the fifth increase after the decrease
}

TEST(DivergenceMonitor, AnEqualResidualIsNotAnIncrease) {
  DivergenceMonitor m(DivergenceSettings{});
  m.beginStep();
  EXPECT_EQ(firstDiverged(m, {1.0, 2.0, 3.0, 4.0, 5.0, 5.0, 6.0, 7.0, 8.0, 9.0}), -1);
}

TEST(DivergenceMonitor, TheGrowthIterationsSettingIsHonoured) {
  DivergenceMonitor m(DivergenceSettings{1e4, 2});
  m.beginStep();
  EXPECT_EQ(firstDiverged(m, {3.0, 1.0, 2.0, 3.0}), 3);  // 1 -> 2 -> 3: two increases
}

TEST(DivergenceMonitor, FiresAboveTheGrowthFactorTimesTheSmallestNotAtIt) {
  // Powers of two: 1e4 * 0.5 = 5000 exactly. The smallest of the step is 0.5 (second value).
  DivergenceMonitor m(DivergenceSettings{});
  m.beginStep();
  EXPECT_EQ(firstDiverged(m, {1.0, 0.5, 5000.0}), -1);
  EXPECT_TRUE(m.diverged(std::nextafter(5000.0, 1e300)));
  EXPECT_NE(m.reason().find("more than 10000 times the smallest of the step (0.5)"),
            std::string::npos)
      << m.reason();
}

TEST(DivergenceMonitor, FiresAtOnceOnANonFiniteResidual) {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    DivergenceMonitor m(DivergenceSettings{});
    m.beginStep();
    EXPECT_TRUE(m.diverged(bad));
    EXPECT_EQ(m.reason(), "the residual is not finite at sub-iteration 0");
    m.beginStep();
    EXPECT_EQ(firstDiverged(m, {1.0, 0.5}), -1);
    EXPECT_TRUE(m.diverged(bad));
    EXPECT_EQ(m.reason(), "the residual is not finite at sub-iteration 2");
  }
}

TEST(DivergenceMonitor, BeginStepForgetsTheIncreasesAndTheSmallestOfTheLastStep) {
  DivergenceMonitor m(DivergenceSettings{});
  m.beginStep();
  EXPECT_EQ(firstDiverged(m, {1e-6, 2e-6, 3e-6, 4e-6, 5e-6}), -1);  // four increases
  m.beginStep();
  EXPECT_TRUE(m.reason().empty());
  // 1.0 is 2e5 times the last step's smallest and would be a fifth increase: a new step judges
  // it on its own.
  EXPECT_EQ(firstDiverged(m, {1.0, 2.0, 3.0, 4.0, 5.0}), -1);
}

}  // namespace
}  // namespace railcosim::coupler::core
