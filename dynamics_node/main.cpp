// dynamics_node: the dynamics role of railcosim (vehicle–track model, docs/vehicle.md).
//   dynamics_node --standalone CASE.yaml --out DIR   no-wind-load run, CSV results in DIR
//   dynamics_node --modal CASE.yaml [--out DIR]      linearised modes: table + DIR/modes.csv
//   dynamics_node --critical-speed CASE.yaml [--out DIR]  nonlinear critical speed (speed ramp)
//   dynamics_node --check CASE.yaml                  validate the dynamics-related sections
//   dynamics_node --run-id ID [--domain N ...]       the dynamics role of a coupled run over DDS
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "common/app/ReportErrors.hpp"
#include "common/app/SolverNodeMain.hpp"
#include "common/config/CaseDocument.hpp"
#include "common/config/ConfigError.hpp"
#include "coupler_node/config/WholeCaseCheck.hpp"
#include "dynamics_node/app/CriticalSpeedRunner.hpp"
#include "dynamics_node/app/MakeDynamicsModel.hpp"
#include "dynamics_node/app/StandaloneRunner.hpp"
#include "dynamics_node/config/DynamicsCaseReader.hpp"

namespace {

using railcosim::app::kConfigErrorExit;

struct Options {
  std::string standaloneCase;
  std::string modalCase;
  std::string checkCase;
  std::string criticalCase;
  railcosim::dynamics::app::CriticalSpeedSettings critical;
  std::string outDir = "results/dynamics_standalone";
};

int checkCase(const std::string& path) {
  using railcosim::coupler::config::WholeCaseCheck;
  const auto doc = railcosim::config::CaseDocument::fromFile(path);
  // The whole case, as coupler_node --check reads it (docs/case-format.md); this node's role
  // makes the dynamics section (and every file it names) required.
  WholeCaseCheck::run(doc, {WholeCaseCheck::kUnknown, "dynamics_node"});
  std::cout << "dynamics_node: " << path
            << ": the case is valid (shared sections, dynamics and every other node section)\n";
  return 0;
}

int standalone(const std::string& path, const std::string& outDir) {
  const auto doc = railcosim::config::CaseDocument::fromFile(path);
  const auto dc = railcosim::dynamics::config::readDynamicsCase(doc);
  const auto r = railcosim::dynamics::app::runStandalone(dc, outDir);
  std::cout << "dynamics_node: standalone " << path << ": " << r.steps << " steps in " << r.wall_s
            << " s, results in " << outDir << "\n";
  railcosim::dynamics::vehicle::writeSummaryCsv(r.summary, std::cout);
  return 0;
}

int modal(const std::string& path, const std::string& outDir) {
  const auto doc = railcosim::config::CaseDocument::fromFile(path);
  const auto dc = railcosim::dynamics::config::readDynamicsCase(doc);
  const std::string csv = outDir + "/modes.csv";
  railcosim::dynamics::app::runModal(dc, csv, std::cout);
  std::cout << "dynamics_node: all modes in " << csv << "\n";
  return 0;
}

int criticalSpeed(const std::string& path, const Options& o) {
  if (!(o.critical.startSpeed_kmh > o.critical.endSpeed_kmh)) {
    std::cerr << "dynamics_node: error: --start-kmh " << o.critical.startSpeed_kmh
              << " must be above --end-kmh " << o.critical.endSpeed_kmh << "\n";
    return kConfigErrorExit;
  }
  const auto doc = railcosim::config::CaseDocument::fromFile(path);
  const auto dc = railcosim::dynamics::config::readDynamicsCase(doc);
  std::cout << "dynamics_node: critical speed of " << path << " (ideal track, every wheelset "
            << o.critical.disturbance_mm << " mm off, speed " << o.critical.startSpeed_kmh << " -> "
            << o.critical.endSpeed_kmh << " km/h at " << o.critical.deceleration_m_s2
            << " m/s^2)\n";
  const auto r = railcosim::dynamics::app::runCriticalSpeed(dc, o.critical, o.outDir, &std::cout);
  if (!r.limitCycleAtStart) {
    std::cout << "dynamics_node: no limit cycle at " << o.critical.startSpeed_kmh
              << " km/h: the nonlinear critical speed is above the start speed\n";
  } else if (!r.diedOut) {
    std::cout << "dynamics_node: the limit cycle persists down to " << r.criticalSpeed_kmh
              << " km/h (the ramp's end): the nonlinear critical speed is below it\n";
  } else {
    std::cout << "dynamics_node: nonlinear critical speed " << r.criticalSpeed_kmh
              << " km/h (the limit cycle dies out below it)\n";
  }
  std::cout << "dynamics_node: amplitudes in " << o.outDir << "/critical_speed.csv\n";
  return 0;
}

/// Coupled mode over DDS: the protocol adapter drives the vehicle model (docs/protocol.md).
int runCoupled(const railcosim::app::NodeOptions& node) {
  return railcosim::app::runSolverNode<railcosim::core::DynamicsModel>(
      node, [](const std::string& text, const std::string& name) {
        return railcosim::dynamics::app::makeDynamicsModel(
            railcosim::config::CaseDocument::fromText(text, name));
      });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "railcosim dynamics node: 3-car vehicle-track model (wheel-rail contact, "
      "track irregularities, aerodynamic loads)"};
  Options o;
  auto* standaloneOpt = cli.add_option("--standalone", o.standaloneCase,
                                       "run CASE standalone (track irregularities, no wind load)");
  auto* modalOpt =
      cli.add_option("--modal", o.modalCase, "linearised modes of CASE about its equilibrium")
          ->excludes(standaloneOpt);
  auto* criticalOpt =
      cli.add_option("--critical-speed", o.criticalCase,
                     "nonlinear critical speed of CASE: ideal track, lateral wheelset "
                     "disturbance, decreasing speed (docs/vehicle.md)")
          ->excludes(standaloneOpt)
          ->excludes(modalOpt);
  cli.add_option("--start-kmh", o.critical.startSpeed_kmh, "--critical-speed: start speed")
      ->check(CLI::Range(10.0, 1000.0));
  cli.add_option("--end-kmh", o.critical.endSpeed_kmh, "--critical-speed: end speed")
      ->check(CLI::Range(5.0, 1000.0));
  cli.add_option("--deceleration", o.critical.deceleration_m_s2,
                 "--critical-speed: ramp rate [m/s^2]")
      ->check(CLI::Range(0.01, 10.0));
  cli.add_option("--disturbance-mm", o.critical.disturbance_mm,
                 "--critical-speed: initial lateral offset of every wheelset [mm]")
      ->check(CLI::Range(0.1, 12.0));
  cli.add_option("--out", o.outDir, "results folder of --standalone / --modal / --critical-speed");
  cli.add_option("--check", o.checkCase, "validate the dynamics sections of CASE and exit")
      ->excludes(standaloneOpt)
      ->excludes(modalOpt)
      ->excludes(criticalOpt);
  railcosim::app::NodeOptions node;
  railcosim::app::addNodeOptions(cli, node, "dynamics", false);
  railcosim::app::addSolverNodeOptions(cli, node);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : kConfigErrorExit;
  }
  const bool localMode = !o.checkCase.empty() || !o.standaloneCase.empty() ||
                         !o.modalCase.empty() || !o.criticalCase.empty();
  if (!localMode && node.runId.empty()) {
    std::cerr << "dynamics_node: error: --run-id is required in coupled mode (or give "
                 "--standalone CASE / --modal CASE / --check CASE)\n";
    return kConfigErrorExit;
  }
  return railcosim::app::reportErrors("dynamics_node", [&] {
    if (!o.checkCase.empty()) return checkCase(o.checkCase);
    if (!o.standaloneCase.empty()) return standalone(o.standaloneCase, o.outDir);
    if (!o.modalCase.empty()) return modal(o.modalCase, o.outDir);
    if (!o.criticalCase.empty()) return criticalSpeed(o.criticalCase, o);
    return runCoupled(node);
  });
}
