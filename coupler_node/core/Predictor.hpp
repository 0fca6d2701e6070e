#pragma once

#include <deque>

#include <Eigen/Core>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"
#include "coupler_node/core/CouplerSettings.hpp"

namespace railcosim::coupler::core {

/// Extrapolates accepted values to the end of the next step for sub-iteration 0, assuming a
/// constant step: constant x_n; linear 2 x_n - x_{n-1}; quadratic 3 x_n - 3 x_{n-1} + x_{n-2}.
/// Falls back to the highest order the history allows.
class Predictor {
 public:
  explicit Predictor(PredictorKind kind) : kind_(kind) {}
  void accept(const Eigen::VectorXd& value);
  Eigen::VectorXd predict() const;
  bool empty() const { return history_.empty(); }
  /// Restart: the accepted values kept (newest first); size checks the coupled vector length.
  void saveState(railcosim::core::StateWriter& out, const std::string& name) const;
  void restoreState(railcosim::core::StateReader& in, const std::string& name, long size);

 private:
  PredictorKind kind_;
  std::deque<Eigen::VectorXd> history_;  // newest first, at most 3
};

}  // namespace railcosim::coupler::core
