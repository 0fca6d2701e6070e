#pragma once

#include <Eigen/Core>

#include "coupler_node/core/CouplerSettings.hpp"

namespace railcosim::coupler::core {

/// Residual norms of one coupled quantity (kinematics or loads) at one sub-iteration.
struct ResidualNorms {
  double relative = 0.0;  ///< |W r| / |W h|, block-weighted
  double absolute = 0.0;  ///< RMS of r in SI units
  bool converged = false;
};

/// Convergence test of one quantity: converged when the relative norm is below its tolerance
/// or the absolute norm is below its (non-zero) tolerance.
class ConvergenceMeasure {
 public:
  explicit ConvergenceMeasure(QuantityTolerance tolerance) : tolerance_(tolerance) {}
  /// r = h - x residual, h the new value, w the block weights.
  ResidualNorms measure(const Eigen::VectorXd& r, const Eigen::VectorXd& h,
                        const Eigen::VectorXd& w) const;

 private:
  QuantityTolerance tolerance_;
};

}  // namespace railcosim::coupler::core
