#include "fluid_node/app/MakeFluidModel.hpp"

#include "fluid_node/config/FluidCaseReader.hpp"

namespace railcosim::fluid::app {

std::unique_ptr<railcosim::core::FluidModel> makeFluidModel(
    const railcosim::config::CaseDocument& doc) {
  return makeTunnelFluidModel(config::readFluidCase(doc));
}

std::unique_ptr<core::TunnelFluidModel> makeTunnelFluidModel(const config::FluidCase& fluidCase) {
  return std::make_unique<core::TunnelFluidModel>(fluidCase.spec);
}

}  // namespace railcosim::fluid::app
