#pragma once

#include "coupler_node/core/Acceleration.hpp"

namespace railcosim::coupler::core {

/// Dynamic relaxation with Aitken's delta-squared factor (Irons & Tuck 1969; Kuettler & Wall
/// 2008, Comput. Mech. 43, eq. 44): omega_k = -omega_{k-1} (r_{k-1}, r_k - r_{k-1}) /
/// |r_k - r_{k-1}|^2 in the weighted inner product; omega_0 = the initial relaxation each step.
class AitkenAcceleration final : public Acceleration {
 public:
  explicit AitkenAcceleration(double initialOmega);
  void beginStep(const Eigen::VectorXd& weights) override;
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) override;
  void endStep() override {}
  double omega() const override { return omega_; }

 private:
  double initialOmega_;
  double omega_;
  Eigen::VectorXd weights_;
  Eigen::VectorXd previousResidual_;
  bool first_ = true;
};

}  // namespace railcosim::coupler::core
