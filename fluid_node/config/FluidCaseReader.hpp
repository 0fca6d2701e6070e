#pragma once

#include "common/config/CaseDocument.hpp"
#include "fluid_node/config/FluidCase.hpp"

namespace railcosim::fluid::config {

/// Reads and validates the fluid node's sections of a case: train, tunnel and fluid strictly
/// (unknown keys rejected with the allowed list), run.t_end_s and run.dt_s only (the coupler owns
/// the rest of run and the top level). Throws railcosim::config::ConfigError naming the YAML
/// path, line, value and what is allowed. Key reference: docs/fluid.md.
FluidCase readFluidCase(const railcosim::config::CaseDocument& doc);

}  // namespace railcosim::fluid::config
