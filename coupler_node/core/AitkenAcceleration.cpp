#include "coupler_node/core/AitkenAcceleration.hpp"

#include <cmath>

namespace railcosim::coupler::core {

AitkenAcceleration::AitkenAcceleration(double initialOmega)
    : initialOmega_(initialOmega), omega_(initialOmega) {}

void AitkenAcceleration::beginStep(const Eigen::VectorXd& weights) {
  weights_ = weights;
  first_ = true;
  omega_ = initialOmega_;
}

Eigen::VectorXd AitkenAcceleration::next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) {
  const Eigen::VectorXd r = (h - x).cwiseProduct(weights_);
  if (first_) {
    omega_ = initialOmega_;
    first_ = false;
  } else {
    const Eigen::VectorXd dr = r - previousResidual_;
    const double denom = dr.squaredNorm();
    if (denom > 0.0 && std::isfinite(denom)) omega_ = -omega_ * previousResidual_.dot(dr) / denom;
  }
  previousResidual_ = r;
  return x + omega_ * (h - x);
}

}  // namespace railcosim::coupler::core
