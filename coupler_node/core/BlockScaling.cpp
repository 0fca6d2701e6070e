#include "coupler_node/core/BlockScaling.hpp"

#include <cmath>

namespace railcosim::coupler::core {

Eigen::VectorXd BlockScaling::weights(const Eigen::VectorXd& reference, std::size_t perBody) {
  const auto n = static_cast<std::size_t>(reference.size());
  const std::size_t bodies = perBody == 0 ? 0 : n / perBody;
  const std::size_t blocks = perBody / 3;  // groups of three components
  Eigen::VectorXd w = Eigen::VectorXd::Ones(reference.size());
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    double sum = 0.0;
    for (std::size_t b = 0; b < bodies; ++b) {
      for (std::size_t c = 0; c < 3; ++c) {
        const double v = reference[static_cast<Eigen::Index>(b * perBody + blk * 3 + c)];
        sum += v * v;
      }
    }
    const double rms = std::sqrt(sum / static_cast<double>(3 * bodies));
    const double weight = (rms > 0.0 && std::isfinite(rms)) ? 1.0 / rms : 1.0;
    for (std::size_t b = 0; b < bodies; ++b) {
      for (std::size_t c = 0; c < 3; ++c) {
        w[static_cast<Eigen::Index>(b * perBody + blk * 3 + c)] = weight;
      }
    }
  }
  return w;
}

Eigen::VectorXd BlockScaling::kinematicsWeights(const Eigen::VectorXd& reference) {
  return weights(reference, 18);
}

Eigen::VectorXd BlockScaling::loadWeights(const Eigen::VectorXd& reference) {
  return weights(reference, 6);
}

}  // namespace railcosim::coupler::core
