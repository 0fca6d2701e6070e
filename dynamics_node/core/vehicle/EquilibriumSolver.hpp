#pragma once

#include <Eigen/Core>

#include "dynamics_node/core/vehicle/MultibodySystem.hpp"

namespace railcosim::dynamics::vehicle {

/// Result of the static equilibrium search.
struct Equilibrium {
  Eigen::VectorXd state;  ///< y with ẏ = 0 except the cyclic spin angles
  int iterations = 0;
  double maxAcceleration = 0.0;  ///< max |v̇| left [m/s², rad/s²]
};

/// Steady state of a MultibodySystem on the ideal track at its speed: f(y) = 0 for every state
/// except the cyclic wheelset spin angles (their rates, the spin corrections, are unknowns).
/// Start: every wheelset is lowered onto the rails by bisection on its vertical equation, then
/// Newton with the finite-difference Jacobian (FdJacobian) and step halving. loads: the applied
/// body loads of MultibodySystem::rhs held constant (6 per car), nullptr for none.
class EquilibriumSolver {
 public:
  static Equilibrium solve(const MultibodySystem& sys, double t_s = 0.0, int maxIterations = 30,
                           const double* loads = nullptr);
};

}  // namespace railcosim::dynamics::vehicle
