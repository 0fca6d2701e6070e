#pragma once

#include "coupler_node/core/Acceleration.hpp"

namespace railcosim::coupler::core {

/// x_{k+1} = x_k + omega r_k with a fixed omega (omega = 1: plain Gauss-Seidel/Jacobi).
class ConstantRelaxation final : public Acceleration {
 public:
  explicit ConstantRelaxation(double omega);
  void beginStep(const Eigen::VectorXd&) override {}
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) override;
  void endStep() override {}
  double omega() const override { return omega_; }

 private:
  double omega_;
};

}  // namespace railcosim::coupler::core
