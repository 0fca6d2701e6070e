#pragma once

#include <string>

#include "common/config/ConfigNode.hpp"
#include "dynamics_node/core/vehicle/VehicleParams.hpp"

namespace railcosim::dynamics::config {

/// Reads a vehicle parameter file (cases/paper/vehicle_crh3.yaml; docs/vehicle.md §3) into
/// VehicleParams. Every key is required and range-checked; unknown keys are rejected. Errors are
/// railcosim::config::ConfigError naming file:line, the YAML path, the value and what is allowed.
class VehicleFileReader {
 public:
  static vehicle::VehicleParams read(const std::string& path);
  static vehicle::VehicleParams read(const railcosim::config::ConfigNode& root);
};

}  // namespace railcosim::dynamics::config
