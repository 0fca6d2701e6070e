#pragma once

#include <Eigen/Core>

#include "dynamics_node/core/vehicle/MultibodySystem.hpp"

namespace railcosim::dynamics::vehicle {

/// Jacobian ∂f/∂y of MultibodySystem::rhs by central differences with a fixed absolute step
/// per state (2n right-hand sides). Steps: 1e-6 in every state (m, rad, m/s, rad/s) — small
/// against the static Hertz approach (~1e-4 m), large against round-off.
class FdJacobian {
 public:
  static Eigen::MatrixXd compute(const MultibodySystem& sys, double t_s, const Eigen::VectorXd& y,
                                 const double* loads, double step = 1e-6);
};

}  // namespace railcosim::dynamics::vehicle
