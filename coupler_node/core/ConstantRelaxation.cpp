#include "coupler_node/core/ConstantRelaxation.hpp"

namespace railcosim::coupler::core {

ConstantRelaxation::ConstantRelaxation(double omega) : omega_(omega) {}

Eigen::VectorXd ConstantRelaxation::next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) {
  return x + omega_ * (h - x);
}

}  // namespace railcosim::coupler::core
