#pragma once

#include <string>
#include <vector>

#include "common/config/CaseDocument.hpp"

namespace railcosim::coupler::config {

/// The whole-case check behind `--check` of the coupler and of every node of this build.
///
/// Validates the shared sections, then every node section through the reader of the node that
/// reads it: each section the case has (`fluid`, `dynamics`, `verification`,
/// `nodes.simple_dynamics`), and the section the run's role commands need even when it is
/// missing (a run whose dynamics command is dynamics_node needs `dynamics`). The dynamics reader
/// opens and parses every file it names (vehicle, irregularity, profiles). So a case that passes
/// is not refused later by one of these nodes. Sections of other third-party nodes
/// (`nodes.<name>`) are checked by those nodes when they start.
class WholeCaseCheck {
 public:
  /// The programs that will take the roles: a command line (first word used, path stripped);
  /// empty: the case's launch.fluid / launch.dynamics, else defaultFluidProgram() / dynamics_node;
  /// kUnknown: not known (a node's own --check), so only the sections present are read.
  static constexpr const char* kUnknown = "*";
  struct Roles {
    std::string fluidCommand;
    std::string dynamicsCommand;
  };

  /// The fluid program of a case without launch.fluid: openfoam_fluid_node for fluid.model
  /// openfoam, else fluid_node.
  static std::string defaultFluidProgram(const railcosim::config::CaseDocument& document);

  /// Throws config::ConfigError on the first problem; returns the node sections it validated.
  static std::vector<std::string> run(const railcosim::config::CaseDocument& document,
                                      const Roles& roles);
};

}  // namespace railcosim::coupler::config
