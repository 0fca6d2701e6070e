// BlockScaling: every group of three components (a translation or rotation of pos, vel, acc;
// a force or a moment) gets the weight 1 / RMS of that group over all bodies of the reference,
// 1 where the group is zero or not finite. Hand-computed references with exact RMS values.
#include "coupler_node/core/BlockScaling.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace railcosim::coupler::core {
namespace {

/// Two bodies of a flattened LoadSet: body 0 force (4, 2, 2), moment 0; body 1 force 0, moment
/// (8, 4, 4). Forces: (16 + 4 + 4) / 6 = 4, RMS 2; moments: (64 + 16 + 16) / 6 = 16, RMS 4.
Eigen::VectorXd twoBodyLoads() {
  Eigen::VectorXd l(12);
  l << 4, 2, 2, 0, 0, 0, 0, 0, 0, 8, 4, 4;
  return l;
}

TEST(BlockScaling, LoadWeightsAreOneOverTheRmsOfForcesAndOfMomentsOverAllBodies) {
  const Eigen::VectorXd w = BlockScaling::loadWeights(twoBodyLoads());
  ASSERT_EQ(w.size(), 12);
  for (int b = 0; b < 2; ++b) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(w[6 * b + c], 0.5) << "force of body " << b;        // 1 / 2
      EXPECT_EQ(w[6 * b + 3 + c], 0.25) << "moment of body " << b;  // 1 / 4, also where zero
    }
  }
}

TEST(BlockScaling, KinematicsWeightsHaveSixBlocksPerBodyAndOneWhereABlockIsZero) {
  // One body: position translation (0.5, 0.5, 0.5): RMS 0.5; rotation 0; velocity translation
  // (5, 1, 1): 27 / 3 = 9, RMS 3; the rest 0.
  Eigen::VectorXd k = Eigen::VectorXd::Zero(18);
  k.segment<3>(0) << 0.5, 0.5, 0.5;
  k.segment<3>(6) << 5, 1, 1;
  const Eigen::VectorXd w = BlockScaling::kinematicsWeights(k);
  ASSERT_EQ(w.size(), 18);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(w[c], 2.0);
    EXPECT_EQ(w[3 + c], 1.0);
    EXPECT_EQ(w[6 + c], 1.0 / 3.0);
    for (int blk = 3; blk < 6; ++blk) EXPECT_EQ(w[3 * blk + c], 1.0) << "block " << blk;
  }
}

TEST(BlockScaling, ANonFiniteBlockGetsWeightOne) {
  Eigen::VectorXd l = twoBodyLoads();
  l[0] = std::numeric_limits<double>::infinity();
  l[9] = std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd w = BlockScaling::loadWeights(l);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(w[i], 1.0) << i;
}

TEST(BlockScaling, EveryScaledNonZeroBlockOfTheReferenceHasRmsOne) {
  const Eigen::VectorXd l = twoBodyLoads();
  const Eigen::VectorXd s = l.cwiseProduct(BlockScaling::loadWeights(l));
  const auto rms = [&](int first) {
    double sum = 0.0;
    for (int b = 0; b < 2; ++b) sum += s.segment<3>(6 * b + first).squaredNorm();
    return std::sqrt(sum / 6.0);
  };
  EXPECT_EQ(rms(0), 1.0);
  EXPECT_EQ(rms(3), 1.0);
}

TEST(BlockScaling, ScalingThenUnscalingIsTheIdentity) {
  // Weights are positive and finite, so r -> W r -> W^-1 (W r) gives r back: exactly for the
  // power-of-two weights, to one rounding (half an ulp of each product and quotient) for 1/3.
  Eigen::VectorXd k = Eigen::VectorXd::Zero(36);
  k.segment<3>(0) << 0.5, 0.5, 0.5;
  k.segment<3>(24) << 5, 1, 1;  // body 1's velocity translation: with body 0's zeros, RMS 3/sqrt2
  const Eigen::VectorXd w = BlockScaling::kinematicsWeights(k);
  for (int i = 0; i < w.size(); ++i) {
    EXPECT_GT(w[i], 0.0);
    EXPECT_TRUE(std::isfinite(w[i]));
  }
  Eigen::VectorXd r(36);
  for (int i = 0; i < 36; ++i) r[i] = std::sin(1.0 + i) * std::pow(10.0, i % 7 - 3);
  const Eigen::VectorXd back = r.cwiseProduct(w).cwiseQuotient(w);
  for (int i = 0; i < 36; ++i) {
    EXPECT_NEAR(back[i], r[i], 2.0 * std::numeric_limits<double>::epsilon() * std::fabs(r[i])) << i;
  }
  const Eigen::VectorXd l = twoBodyLoads();
  const Eigen::VectorXd wl = BlockScaling::loadWeights(l);
  EXPECT_TRUE(Eigen::VectorXd(l.cwiseProduct(wl).cwiseQuotient(wl)) == l);  // 1/2 and 1/4: exact
}

}  // namespace
}  // namespace railcosim::coupler::core
