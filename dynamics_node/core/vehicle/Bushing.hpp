#pragma once

#include <Eigen/Core>

#include "dynamics_node/core/vehicle/AttachmentFrame.hpp"

namespace railcosim::dynamics::vehicle {

/// Linear spring–damper between two markers, per track direction, with a static preload:
/// force on b = preload − K·(d_b − d_a) − C·(v_b − v_a); a gets the opposite (springs, air
/// springs, rotary-arm joints, couplers).
struct Bushing {
  Marker a, b;
  Eigen::Vector3d stiffness_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d damping_Ns_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d preload_N = Eigen::Vector3d::Zero();  ///< on b at zero deflection
};

}  // namespace railcosim::dynamics::vehicle
