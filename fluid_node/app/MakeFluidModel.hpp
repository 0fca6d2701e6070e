#pragma once

#include <memory>

#include "common/config/CaseDocument.hpp"
#include "common/core/CoupledModel.hpp"
#include "fluid_node/config/FluidCase.hpp"
#include "fluid_node/core/TunnelFluidModel.hpp"

namespace railcosim::fluid::app {

/// Builds the fluid model of a case (validates train, tunnel, fluid, run.t_end_s/dt_s; throws
/// railcosim::config::ConfigError on bad input). The model starts at t = 0 with the train at
/// train.nose_start_x_m; loads are for the bodies of train.cars in order.
std::unique_ptr<railcosim::core::FluidModel> makeFluidModel(
    const railcosim::config::CaseDocument& doc);

/// The same for an already read case, with the concrete type (standalone mode, tests).
std::unique_ptr<core::TunnelFluidModel> makeTunnelFluidModel(const config::FluidCase& fluidCase);

}  // namespace railcosim::fluid::app
