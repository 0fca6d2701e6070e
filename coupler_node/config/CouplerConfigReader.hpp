#pragma once

#include "common/config/CaseDocument.hpp"
#include "coupler_node/core/CouplerSettings.hpp"

namespace railcosim::coupler::config {

/// Validates the sections the coupler owns (top-level key set, run, coupling, launch and the
/// names of train.cars) and returns them as settings. Throws config::ConfigError whose message
/// names the file, line, YAML path, value and what is allowed (docs/case-format.md).
core::CouplerSettings readCouplerSettings(const railcosim::config::CaseDocument& document);

}  // namespace railcosim::coupler::config
