#pragma once

#include <Eigen/Core>

#include "dynamics_node/core/vehicle/AttachmentFrame.hpp"

namespace railcosim::dynamics::vehicle {

/// A damper c in series with its joint stiffness k_s along a fixed axis: one internal state s
/// (the damper stroke). With δ = axis·(d_b − d_a): f = k_s (δ − s) = c ṡ; force on b = −f·axis.
struct MaxwellDamper {
  Marker a, b;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double damping_Ns_m = 0.0;
  double seriesStiffness_N_m = 0.0;
  int state = -1;  ///< index of s among the internal states
};

}  // namespace railcosim::dynamics::vehicle
