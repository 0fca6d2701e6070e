#include "coupler_node/app/CommandLine.hpp"

#include <iostream>

#include <CLI/CLI.hpp>

#include "common/config/CaseSchema.hpp"
#include "coupler_node/dds/CouplerExit.hpp"

namespace railcosim::coupler::app {

int parseCommandLine(int argc, char** argv, CommandLine& out) {
  CLI::App cli{
      "railcosim coupler: reads a case, drives fluid and dynamics nodes over DDS, "
      "writes the results folder"};
  auto* caseOpt = cli.add_option("case", out.casePath, "case file (YAML)");
  cli.add_option("-o,--output", out.output, "results folder (default results/<case>-<run id>)");
  cli.add_option("--set", out.overrides, "override a case value, KEY.PATH=VALUE (repeatable)");
  cli.add_flag("--check", out.check,
               "validate the case, print the roles and launch commands it needs, and exit");
  cli.add_option("--fluid-command", out.fluidCommand,
                 "with --check: the fluid-role command that will run (default: launch.fluid, "
                 "else fluid_node)");
  cli.add_option("--dynamics-command", out.dynamicsCommand,
                 "with --check: the dynamics-role command that will run (default: "
                 "launch.dynamics, else dynamics_node)");
  bool printSchema = false;
  cli.add_flag("--print-schema", printSchema,
               "print the shared case schema as Markdown (docs/case-format.md) and exit");
  cli.add_flag("--force", out.force, "write into an existing, non-empty results folder");
  cli.add_flag("--no-progress", out.noProgress, "no live progress line on the terminal");
  std::int64_t fromStep = 0;
  cli.add_option("--restart", out.restartDir,
                 "continue the run in this results folder from its newest complete checkpoint "
                 "(docs/restart.md); the case must be the run's, only run.t_end_s may change");
  auto* fromStepOpt =
      cli.add_option("--from-step", fromStep,
                     "with --restart: the checkpoint of this accepted step instead of the newest")
          ->check(CLI::Range(std::int64_t{0}, std::int64_t{4294967295}, "STEP 0..4294967295"));
  railcosim::app::addNodeOptions(cli, out.node, "coupler", false);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }

  if (printSchema) {
    std::cout << railcosim::config::CaseSchema::markdown();
    return 0;
  }
  if (caseOpt->count() == 0) {
    std::cerr << "coupler_node: error: the case file is required (see --help)\n";
    return static_cast<int>(dds::CouplerExit::ConfigError);
  }
  if (fromStepOpt->count() > 0) out.fromStep = static_cast<std::uint32_t>(fromStep);
  return -1;
}

}  // namespace railcosim::coupler::app
