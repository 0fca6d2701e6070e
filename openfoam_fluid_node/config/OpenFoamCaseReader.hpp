#pragma once

#include "common/config/CaseDocument.hpp"
#include "openfoam_fluid_node/config/OpenFoamCase.hpp"

namespace railcosim::openfoam::config {

/// Reads and validates a case for the OpenFOAM fluid node (fluid.model: openfoam): run.t_end_s,
/// run.dt_s, train, tunnel, fluid.atmosphere, fluid.probes.tunnel and fluid.openfoam (unknown
/// keys rejected; the keys of the tunnel1d model are allowed and ignored, so that a case can
/// extend one written for fluid_node). Checks that the generator can mesh the geometry: an
/// unmeshable one is a ConfigError naming the key to change. Key reference: docs/openfoam.md.
OpenFoamCase readOpenFoamCase(const railcosim::config::CaseDocument& doc);

/// True when the case's fluid.model is openfoam (no other validation).
bool isOpenFoamCase(const railcosim::config::CaseDocument& doc);

}  // namespace railcosim::openfoam::config
