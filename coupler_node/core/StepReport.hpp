#pragma once

#include <vector>

#include "common/core/BodySets.hpp"
#include "coupler_node/core/ConvergenceMeasure.hpp"

namespace railcosim::coupler::core {

/// Residuals of one sub-iteration.
struct IterationRecord {
  unsigned iteration = 0;
  ResidualNorms kinematics;
  ResidualNorms loads;
  double omega = 0.0;
  int columns = 0;
  double wallFluid_s = 0.0;     ///< send of the applied sample to the fluid's answer
  double wallDynamics_s = 0.0;  ///< send of the applied sample to the dynamics' answer
};

/// Outcome of one physical step.
struct StepReport {
  unsigned step = 0;
  double time_s = 0.0;  ///< end of the step
  unsigned iterations = 0;
  bool converged = false;
  railcosim::core::KinematicsSet kinematics;  ///< accepted, at time_s
  railcosim::core::LoadSet loads;             ///< accepted, at time_s
  std::vector<IterationRecord> records;
  double wallFluid_s = 0.0;     ///< waiting for the fluid's answers
  double wallDynamics_s = 0.0;  ///< waiting for the dynamics' answers
  double wallCoupler_s = 0.0;   ///< the coupler's own work (acceleration, norms, sends)
  double wallStep_s = 0.0;
};

}  // namespace railcosim::coupler::core
