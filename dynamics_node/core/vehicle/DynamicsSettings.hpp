#pragma once

#include "dynamics_node/core/vehicle/IntegratorSettings.hpp"

namespace railcosim::dynamics::vehicle {

/// How the aerodynamic loads vary over a coupling step t_n → t_n + Δt.
enum class LoadInterpolation {
  Linear,  ///< F(t) = F_n + (t − t_n)/Δt (F_{n+1} − F_n), F_n the accepted end-of-step input
  Hold     ///< F(t) = F_{n+1} over the whole step
};

/// Model settings besides the train and the track (config: the `dynamics` section).
struct DynamicsSettings {
  IntegratorSettings integrator;
  LoadInterpolation loadInterpolation = LoadInterpolation::Linear;
  double rampLength_m = 20.0;  ///< irregularity fade-in ahead of the leading wheelset at t = 0
};

}  // namespace railcosim::dynamics::vehicle
