#include "coupler_node/config/WholeCaseCheck.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>

#include "common/config/ConfigError.hpp"
#include "common/config/SharedCaseReader.hpp"
#include "dynamics_node/config/DynamicsCaseReader.hpp"
#include "examples/verification/VerificationConfigReader.hpp"
#include "fluid_node/config/FluidCaseReader.hpp"
#include "openfoam_fluid_node/config/OpenFoamCaseReader.hpp"
#include "simple_dynamics_node/config/SettingsError.hpp"
#include "simple_dynamics_node/config/SettingsReader.hpp"
#include "simple_dynamics_node/model/ModelFactory.hpp"

namespace railcosim::coupler::config {
namespace {

/// "build/bin/dynamics_node --answer-on main" -> "dynamics_node"
std::string program(const std::string& command) {
  const std::string first = command.substr(0, command.find(' '));
  return std::filesystem::path(first).filename().string();
}

}  // namespace

std::string WholeCaseCheck::defaultFluidProgram(const railcosim::config::CaseDocument& document) {
  return openfoam::config::isOpenFoamCase(document) ? "openfoam_fluid_node" : "fluid_node";
}

std::vector<std::string> WholeCaseCheck::run(const railcosim::config::CaseDocument& document,
                                             const Roles& roles) {
  const railcosim::config::SharedCase shared = railcosim::config::SharedCaseReader::read(document);
  const railcosim::config::ConfigNode root = document.root();
  const bool fluidRuns = !shared.coupling || shared.coupling->mode != "none";
  const bool openfoam = openfoam::config::isOpenFoamCase(document);
  const std::string fluidCommand = !roles.fluidCommand.empty()    ? roles.fluidCommand
                                   : !shared.launch.fluid.empty() ? shared.launch.fluid
                                                                  : defaultFluidProgram(document);
  const std::string fluid = program(fluidCommand);
  // openfoam_fluid_node generates its OpenFOAM case from the fluid section unless its command
  // names a case of its own.
  const bool generatesFoamCase =
      fluid == "openfoam_fluid_node" && fluidCommand.find("--foam-case") == std::string::npos;
  const std::string dynamics = program(!roles.dynamicsCommand.empty()    ? roles.dynamicsCommand
                                       : !shared.launch.dynamics.empty() ? shared.launch.dynamics
                                                                         : "dynamics_node");
  auto runs = [&](const std::string& name) {
    return dynamics == name || (fluidRuns && fluid == name);
  };

  std::vector<std::string> checked;
  auto check = [&](const std::string& section, bool needed, const std::function<void()>& read) {
    if (!needed && !root.has(section)) return;
    read();
    checked.push_back(section);
  };
  // The section's reader follows fluid.model: openfoam is openfoam_fluid_node's.
  check("fluid", runs("fluid_node") || (fluidRuns && generatesFoamCase), [&] {
    if (openfoam) {
      openfoam::config::readOpenFoamCase(document);
    } else {
      fluid::config::readFluidCase(document);
    }
  });
  check("dynamics", runs("dynamics_node"), [&] { dynamics::config::readDynamicsCase(document); });
  check("verification", runs("verification_fluid_node") || runs("verification_structure_node"),
        [&] { verification::readVerificationSettings(document.text(), document.sourceName()); });
  // The simple dynamics node (a third-party-style example with its own reader) reads train and
  // nodes.simple_dynamics.
  const bool simpleSection = root.has("nodes") && root.child("nodes").has("simple_dynamics");
  if (runs("simple_dynamics_node") || simpleSection) {
    try {
      // The node's own --check builds its model, which reads the track file: so does this.
      simple_dynamics::model::makeModel(
          simple_dynamics::config::SettingsReader::fromText(document.text()));
    } catch (const std::exception& e) {
      throw railcosim::config::ConfigError(document.sourceName() +
                                           ": simple_dynamics_node: " + e.what());
    }
    checked.emplace_back("nodes.simple_dynamics");
  }
  return checked;
}

}  // namespace railcosim::coupler::config
