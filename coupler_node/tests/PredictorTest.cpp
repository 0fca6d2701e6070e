#include <gtest/gtest.h>

#include "coupler_node/core/DivergenceMonitor.hpp"
#include "coupler_node/core/Predictor.hpp"

namespace railcosim::coupler::core {
namespace {

Eigen::VectorXd v(double a) {
  return Eigen::VectorXd::Constant(2, a);
}

TEST(Predictor, ConstantHoldsTheLastValue) {
  Predictor p(PredictorKind::Constant);
  p.accept(v(1.0));
  p.accept(v(3.0));
  EXPECT_DOUBLE_EQ(p.predict()[0], 3.0);
}

TEST(Predictor, LinearIsExactForLinearHistories) {
  Predictor p(PredictorKind::Linear);
  p.accept(v(1.0));
  EXPECT_DOUBLE_EQ(p.predict()[0], 1.0);  // one value: falls back to constant
  p.accept(v(3.0));
  EXPECT_DOUBLE_EQ(p.predict()[1], 5.0);
}

TEST(Predictor, QuadraticIsExactForQuadraticHistories) {
  Predictor p(PredictorKind::Quadratic);
  for (double t : {0.0, 1.0, 2.0}) p.accept(v(t * t));
  EXPECT_DOUBLE_EQ(p.predict()[0], 9.0);
}

TEST(DivergenceMonitor, ConsecutiveGrowthIsDivergence) {
  DivergenceMonitor m({1e9, 4});
  m.beginStep();
  double r = 1.0;
  bool diverged = false;
  for (int k = 0; k < 10 && !diverged; ++k, r *= 2.0) diverged = m.diverged(r);
  EXPECT_TRUE(diverged);
  EXPECT_NE(m.reason().find("consecutive"), std::string::npos);
}

TEST(DivergenceMonitor, ConvergingResidualWithOneBumpIsNotDivergence) {
  DivergenceMonitor m({1e4, 3});
  m.beginStep();
  for (double r : {1.0, 0.5, 0.8, 0.1, 0.05, 0.2, 0.01}) EXPECT_FALSE(m.diverged(r));
}

TEST(DivergenceMonitor, NonFiniteResidualIsDivergence) {
  DivergenceMonitor m({1e4, 3});
  m.beginStep();
  EXPECT_FALSE(m.diverged(1.0));
  EXPECT_TRUE(m.diverged(std::nan("")));
}

TEST(DivergenceMonitor, GrowthFactorAboveTheSmallestResidual) {
  DivergenceMonitor m({100.0, 50});
  m.beginStep();
  EXPECT_FALSE(m.diverged(1.0));
  EXPECT_FALSE(m.diverged(0.01));
  EXPECT_FALSE(m.diverged(0.5));
  EXPECT_TRUE(m.diverged(1.5));
}

}  // namespace
}  // namespace railcosim::coupler::core
