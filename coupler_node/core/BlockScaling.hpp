#pragma once

#include <cstddef>

#include <Eigen/Core>

namespace railcosim::coupler::core {

/// Weights that make every physical block of a coupling vector count alike: translations and
/// rotations of pos, vel and acc, forces and moments. Each block's weight is 1 / RMS of that
/// block in a reference vector (the last accepted values), 1 where the block is zero.
class BlockScaling {
 public:
  /// Weights for a flattened KinematicsSet (18 per body).
  static Eigen::VectorXd kinematicsWeights(const Eigen::VectorXd& reference);
  /// Weights for a flattened LoadSet (6 per body).
  static Eigen::VectorXd loadWeights(const Eigen::VectorXd& reference);

 private:
  static Eigen::VectorXd weights(const Eigen::VectorXd& reference, std::size_t perBody);
};

}  // namespace railcosim::coupler::core
