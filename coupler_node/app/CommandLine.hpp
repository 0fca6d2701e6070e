#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/app/NodeOptions.hpp"

namespace railcosim::coupler::app {

/// The command line of coupler_node, parsed once (docs/protocol.md §7, docs/restart.md).
struct CommandLine {
  std::string casePath;                   ///< the case file (YAML)
  std::string output;                     ///< --output; empty: results/<case>-<run id>
  std::vector<std::string> overrides;     ///< --set KEY.PATH=VALUE
  bool check = false;                     ///< --check: validate the case and exit
  std::string fluidCommand;               ///< with --check: the fluid-role command
  std::string dynamicsCommand;            ///< with --check: the dynamics-role command
  bool force = false;                     ///< write into an existing, non-empty results folder
  bool noProgress = false;                ///< no live progress line on the terminal
  std::string restartDir;                 ///< --restart RESULTS_DIR; empty: a new run
  std::optional<std::uint32_t> fromStep;  ///< --from-step
  railcosim::app::NodeOptions node;
};

/// Parses argv into `out`. Returns the exit code to use when the process should end now
/// (--help: 0, an invalid option: CLI11's code, --print-schema: 0 after printing the schema,
/// no case file: CouplerExit::ConfigError with a message), or -1 to go on.
int parseCommandLine(int argc, char** argv, CommandLine& out);

}  // namespace railcosim::coupler::app
