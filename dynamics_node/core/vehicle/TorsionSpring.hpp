#pragma once

#include "dynamics_node/core/vehicle/AttachmentFrame.hpp"

namespace railcosim::dynamics::vehicle {

/// Rotational spring between two frames about one rotation component (anti-roll bar):
/// moment on b = −k (θ_b − θ_a), on a the opposite.
struct TorsionSpring {
  int frameA = -1, frameB = -1;
  Component component = Component::Roll;
  double stiffness_Nm_rad = 0.0;
};

}  // namespace railcosim::dynamics::vehicle
