#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "dynamics_node/core/vehicle/MultibodySystem.hpp"
#include "dynamics_node/core/vehicle/TrainLayout.hpp"

namespace railcosim::dynamics::vehicle {

/// One oscillatory mode of the linearised system.
struct Mode {
  double frequency_Hz = 0.0;        ///< undamped, |λ|/2π
  double dampedFrequency_Hz = 0.0;  ///< Im λ / 2π
  double dampingRatio = 0.0;        ///< −Re λ / |λ| (< 0: unstable)
  int car = -1;                     ///< car of the dominant body
  double share = 0.0;               ///< kinetic-energy share of the dominant body
  double runningGearShare = 0.0;    ///< kinetic-energy share of all bogies and wheelsets
  std::string description;          ///< e.g. "car 0 body bounce"
};

/// Modal analysis about the static equilibrium (docs/vehicle.md §6): eigenvalues of the state
/// matrix A = ∂f/∂y (finite differences, FdJacobian) without the cyclic spin angles, including
/// the creep forces at the running speed and the Maxwell damper states. Each complex pair is a
/// mode; its description names the body with the largest kinetic-energy share m_i|q_i|² and its
/// dominant motion; car-body lateral–roll modes are "lower sway" (roll centre below the CG) or
/// "upper sway" (above). A car-body lateral, yaw or sway mode in which the bogies and wheelsets
/// hold at least a quarter of the kinetic energy is "hunting": the bogies' kinematic motion
/// coupled to the car body (car-body hunting, docs/vehicle.md §6.1), named with the body motion,
/// e.g. "car 1 body hunting (upper sway)". Real (overdamped) eigenvalues are not listed.
class ModalAnalysis {
 public:
  static std::vector<Mode> compute(const MultibodySystem& sys, const TrainLayout& layout,
                                   const Eigen::MatrixXd& jacobian);
};

}  // namespace railcosim::dynamics::vehicle
