// fluid_node: the fluid role of railcosim (tunnel aerodynamics, docs/fluid.md).
//   fluid_node --standalone CASE.yaml --out DIR   nominal train path, CSV results in DIR
//   fluid_node --check CASE.yaml                  validate the fluid-related sections
//   fluid_node --run-id ID [--domain N ...]       the fluid role of a coupled run over DDS
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "common/app/ReportErrors.hpp"
#include "common/app/SolverNodeMain.hpp"
#include "common/config/CaseDocument.hpp"
#include "common/config/ConfigError.hpp"
#include "coupler_node/config/WholeCaseCheck.hpp"
#include "fluid_node/app/MakeFluidModel.hpp"
#include "fluid_node/app/StandaloneRunner.hpp"
#include "fluid_node/config/FluidCaseReader.hpp"

namespace {

using railcosim::app::kConfigErrorExit;

struct Options {
  std::string standaloneCase;
  std::string checkCase;
  std::string outDir = "results/fluid_standalone";
};

int checkCase(const std::string& path) {
  using railcosim::coupler::config::WholeCaseCheck;
  const auto doc = railcosim::config::CaseDocument::fromFile(path);
  railcosim::fluid::config::readFluidCase(doc);
  // The whole case, as coupler_node --check reads it (docs/case-format.md).
  WholeCaseCheck::run(doc, {"fluid_node", WholeCaseCheck::kUnknown});
  std::cout << "fluid_node: " << path
            << ": the case is valid (shared sections, fluid and every other node section)\n";
  return 0;
}

int standalone(const std::string& path, const std::string& outDir) {
  const auto doc = railcosim::config::CaseDocument::fromFile(path);
  const auto fluidCase = railcosim::fluid::config::readFluidCase(doc);
  const auto result = railcosim::fluid::app::runStandalone(fluidCase, outDir);
  std::cout << "fluid_node: standalone " << path << ": " << result.steps << " steps in "
            << result.wall_s << " s, results in " << outDir << "\n";
  return 0;
}

/// Coupled mode over DDS: the protocol adapter drives the tunnel model (docs/protocol.md).
int runCoupled(const railcosim::app::NodeOptions& node) {
  return railcosim::app::runSolverNode<railcosim::core::FluidModel>(
      node, [](const std::string& text, const std::string& name) {
        return railcosim::fluid::app::makeFluidModel(
            railcosim::config::CaseDocument::fromText(text, name));
      });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"railcosim fluid node: quasi-1D tunnel aerodynamics and per-car loads"};
  Options o;
  auto* standaloneOpt = cli.add_option("--standalone", o.standaloneCase,
                                       "run CASE standalone (nominal train path, no car motion)");
  cli.add_option("--out", o.outDir, "results folder of --standalone")->needs(standaloneOpt);
  cli.add_option("--check", o.checkCase, "validate the fluid sections of CASE and exit")
      ->excludes(standaloneOpt);
  railcosim::app::NodeOptions node;
  railcosim::app::addNodeOptions(cli, node, "fluid", false);
  railcosim::app::addSolverNodeOptions(cli, node);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : kConfigErrorExit;
  }
  const bool localMode = !o.checkCase.empty() || !o.standaloneCase.empty();
  if (!localMode && node.runId.empty()) {
    std::cerr << "fluid_node: error: --run-id is required in coupled mode (or give --standalone "
                 "CASE / --check CASE)\n";
    return kConfigErrorExit;
  }
  return railcosim::app::reportErrors("fluid_node", [&] {
    if (!o.checkCase.empty()) return checkCase(o.checkCase);
    if (!o.standaloneCase.empty()) return standalone(o.standaloneCase, o.outDir);
    return runCoupled(node);
  });
}
