#pragma once

#include <deque>

#include <Eigen/Core>

#include "coupler_node/core/Acceleration.hpp"

namespace railcosim::coupler::core {

/// Interface quasi-Newton with an approximation of the inverse Jacobian from a least-squares
/// model (IQN-ILS; Degroote, Bathe & Vierendeels 2009, Comput. Struct. 87, eqs. 21-26):
///   V = [r_k - r_i], W = [h_k - h_i], alpha = argmin |V alpha + r_k|, x_{k+1} = h_k + W alpha.
/// Columns from the last reuseSteps time steps are appended after the current step's, newest
/// first, up to maxColumns. Linearly dependent columns are removed by a QR filter (QR2 of
/// Haelterman et al. 2016, Comput. Struct. 171: drop a column whose part orthogonal to the
/// newer ones is below epsilon times its norm). Without any column: x + omega0 r.
class IQNILSAcceleration final : public Acceleration {
 public:
  IQNILSAcceleration(double initialOmega, int maxColumns, int reuseSteps, double filterEpsilon);
  void beginStep(const Eigen::VectorXd& weights) override;
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) override;
  void endStep() override;
  double omega() const override { return lastUsedColumns_ == 0 ? initialOmega_ : 0.0; }
  int columns() const override { return lastUsedColumns_; }
  /// The reuse window: the V/W columns of the last reuse_steps steps.
  void saveState(railcosim::core::StateWriter& out) const override;
  void restoreState(railcosim::core::StateReader& in, long size) override;

 private:
  struct Column {
    Eigen::VectorXd dr;  // residual difference, unscaled
    Eigen::VectorXd dh;  // output difference, unscaled
  };

  double initialOmega_;
  int maxColumns_;
  int reuseSteps_;
  double epsilon_;
  Eigen::VectorXd weights_;
  std::deque<Column> current_;           // this step, newest first
  std::deque<std::deque<Column>> past_;  // past steps, newest first
  Eigen::VectorXd previousResidual_;
  Eigen::VectorXd previousOutput_;
  bool first_ = true;
  int lastUsedColumns_ = 0;
};

}  // namespace railcosim::coupler::core
