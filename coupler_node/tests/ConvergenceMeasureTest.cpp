// ConvergenceMeasure: the block-weighted relative norm |W r| / |W h|, the RMS absolute norm
// |r| / sqrt(n) and the converged decision (relative <= tol or, if set, absolute <= tol), on
// vectors chosen so that every norm is exact in binary floating point (3-4-5 and 6-8-10
// triangles), so the values are compared exactly and the thresholds bit for bit.
#include "coupler_node/core/ConvergenceMeasure.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace railcosim::coupler::core {
namespace {

// r = (0, 0, 8, 6), w = (1, 1, 1/2, 1/2): W r = (0, 0, 4, 3), |W r| = 5; h = (6, 8, 0, 0):
// |W h| = 10; relative = 5 / 10 = 0.5. |r| = 10, n = 4: absolute = 10 / 2 = 5.
struct Example {
  Eigen::VectorXd r = (Eigen::VectorXd(4) << 0.0, 0.0, 8.0, 6.0).finished();
  Eigen::VectorXd h = (Eigen::VectorXd(4) << 6.0, 8.0, 0.0, 0.0).finished();
  Eigen::VectorXd w = (Eigen::VectorXd(4) << 1.0, 1.0, 0.5, 0.5).finished();
};

ResidualNorms measured(double relativeTol, double absoluteTol) {
  const Example e;
  return ConvergenceMeasure(QuantityTolerance{relativeTol, absoluteTol}).measure(e.r, e.h, e.w);
}

TEST(ConvergenceMeasure, RelativeNormIsTheWeightedResidualOverTheWeightedValue) {
  EXPECT_EQ(measured(1e-6, 0.0).relative, 0.5);
}

TEST(ConvergenceMeasure, AbsoluteNormIsTheUnweightedRmsOfTheResidual) {
  EXPECT_EQ(measured(1e-6, 0.0).absolute, 5.0);
}

TEST(ConvergenceMeasure, ConvergedWhenTheRelativeNormIsAtTheToleranceNotJustAbove) {
  EXPECT_TRUE(measured(0.5, 0.0).converged);  // <=: the tolerance itself converges
  EXPECT_FALSE(measured(std::nextafter(0.5, 0.0), 0.0).converged);
}

TEST(ConvergenceMeasure, ANonZeroAbsoluteToleranceAloneCanConverge) {
  EXPECT_TRUE(measured(1e-6, 5.0).converged);
  EXPECT_FALSE(measured(1e-6, std::nextafter(5.0, 0.0)).converged);
}

TEST(ConvergenceMeasure, AZeroAbsoluteToleranceIsNotUsed) {
  // A zero residual is relative 0 and converges through the relative test only.
  const Example e;
  const ResidualNorms n =
      ConvergenceMeasure(QuantityTolerance{0.0, 0.0}).measure(Eigen::VectorXd::Zero(4), e.h, e.w);
  EXPECT_EQ(n.relative, 0.0);
  EXPECT_EQ(n.absolute, 0.0);
  EXPECT_TRUE(n.converged);
  EXPECT_FALSE(measured(0.0, 0.0).converged);
}

TEST(ConvergenceMeasure, AResidualOfAZeroValueIsInfinitelyLargeRelatively) {
  const Example e;
  const ConvergenceMeasure m(QuantityTolerance{1e-6, 0.0});
  const ResidualNorms n = m.measure(e.r, Eigen::VectorXd::Zero(4), e.w);
  EXPECT_EQ(n.relative, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(n.converged);
  // Zero residual of a zero value: nothing to converge, relative 0.
  EXPECT_EQ(m.measure(Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(4), e.w).relative, 0.0);
}

TEST(ConvergenceMeasure, AnEmptyQuantityIsConverged) {
  const ResidualNorms n = ConvergenceMeasure(QuantityTolerance{0.0, 0.0})
                              .measure(Eigen::VectorXd(0), Eigen::VectorXd(0), Eigen::VectorXd(0));
  EXPECT_TRUE(n.converged);
  EXPECT_EQ(n.relative, 0.0);
  EXPECT_EQ(n.absolute, 0.0);
}

}  // namespace
}  // namespace railcosim::coupler::core
