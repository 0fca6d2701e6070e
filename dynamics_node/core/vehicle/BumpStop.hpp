#pragma once

#include <Eigen/Core>

#include "dynamics_node/core/vehicle/AttachmentFrame.hpp"

namespace railcosim::dynamics::vehicle {

/// Lateral bump stop: free clearance g, then a progressive rubber law along the axis,
/// e = |δ| − g > 0: |f| = k1·e + k3·e³ opposing δ = axis·(d_b − d_a).
struct BumpStop {
  Marker a, b;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  double clearance_m = 0.02;
  double stiffness_N_m = 0.0;
  double cubic_N_m3 = 0.0;
};

}  // namespace railcosim::dynamics::vehicle
