#pragma once

#include <Eigen/Core>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"

namespace railcosim::coupler::core {

/// Computes the next iterate of a fixed-point problem x = H(x) from the last input x_k and
/// output h_k = H(x_k) (residual r_k = h_k - x_k). Vectors are in SI units; the weights set per
/// step scale them block-wise so that every quantity counts alike in norms and least squares.
///
/// Call sequence per time step: beginStep(weights); next(x_0, h_0); next(x_1, h_1); ...;
/// endStep(). Implementations: ConstantRelaxation, AitkenAcceleration, IQNILSAcceleration.
class Acceleration {
 public:
  virtual ~Acceleration() = default;
  virtual void beginStep(const Eigen::VectorXd& weights) = 0;
  virtual Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) = 0;
  virtual void endStep() = 0;
  /// Relaxation factor of the last next() (0 where not meaningful).
  virtual double omega() const = 0;
  /// Quasi-Newton columns used by the last next() (0 for relaxation methods).
  virtual int columns() const { return 0; }
  /// Restart: what the method carries from one time step to the next (between endStep() and
  /// beginStep()). Relaxation methods start every step afresh and carry nothing.
  virtual void saveState(railcosim::core::StateWriter& out) const { (void)out; }
  virtual void restoreState(railcosim::core::StateReader& in, long size) {
    (void)in;
    (void)size;
  }
};

}  // namespace railcosim::coupler::core
