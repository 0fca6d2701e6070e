#pragma once

#include "common/config/CaseDocument.hpp"
#include "dynamics_node/config/DynamicsCase.hpp"

namespace railcosim::dynamics::config {

/// Reads the dynamics part of a case (docs/vehicle.md §7): the `dynamics` section (strictly:
/// unknown keys are errors), from `train` only speed_m_s, cars[*].name / length_m and
/// nose_start_x_m (train belongs to the fluid node, so no finish() there), and run.t_end_s /
/// run.dt_s. dynamics.vehicle_file and dynamics.irregularity.file are relative to the case file.
/// Throws railcosim::config::ConfigError (one line: file:line, YAML path, value, allowed).
DynamicsCase readDynamicsCase(const railcosim::config::CaseDocument& doc);

}  // namespace railcosim::dynamics::config
