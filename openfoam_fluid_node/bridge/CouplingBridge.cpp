#include "openfoam_fluid_node/bridge/CouplingBridge.hpp"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <CLI/CLI.hpp>

#include "common/app/ExitWatchdog.hpp"
#include "common/app/NodeOptions.hpp"
#include "common/config/CaseDocument.hpp"
#include "common/config/ConfigError.hpp"
#include "common/config/SharedCaseReader.hpp"
#include "common/dds/SolverNode.hpp"
#include "openfoam_fluid_node/bridge/RendezvousFluidModel.hpp"
#include "openfoam_fluid_node/bridge/StepRendezvous.hpp"

namespace railcosim::openfoam::bridge {
namespace {

/// Splits a command line at blanks (the node options never contain blanks).
std::vector<std::string> splitArguments(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words{"openfoam_fluid_node"};
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

app::NodeOptions parseNodeOptions(const std::string& arguments) {
  CLI::App cli{"openfoam_fluid_node (the railcosimCoupling function object)"};
  app::NodeOptions node;
  app::addNodeOptions(cli, node, "fluid", true);
  app::addSolverNodeOptions(cli, node);
  std::vector<std::string> words = splitArguments(arguments);
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  try {
    cli.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    throw config::ConfigError(std::string("openfoam_fluid_node: ") + e.what());
  }
  return node;
}

}  // namespace

struct CouplingBridge::Impl {
  Impl(const std::string& arguments, const std::vector<std::string>& names,
       const std::vector<double>& initialLoads, const std::vector<std::string>& probes,
       const std::vector<double>& initialProbes, double timeout_s,
       const TimeFolderCheckpoint& startFolder)
      : node(parseNodeOptions(arguments)),
        rendezvous(std::chrono::milliseconds(static_cast<long>(timeout_s * 1e3))),
        carNames(names),
        probeNames(probes),
        probes0(initialProbes),
        start(startFolder) {
    if (const char* e = std::getenv("RAILCOSIM_RESTART_ERROR")) restartError = e;
    if (probes0.size() != probeNames.size()) {
      throw std::runtime_error("openfoam_fluid_node: one initial value per probe expected");
    }
    if (initialLoads.size() != carNames.size() * core::kLoadsPerBody) {
      throw std::runtime_error("openfoam_fluid_node: 6 initial load values per car expected");
    }
    loads0 = core::toLoads(Eigen::Map<const Eigen::VectorXd>(
        initialLoads.data(), static_cast<Eigen::Index>(initialLoads.size())));
    dds::SolverNodeOptions o;
    o.dds = app::toDdsSettings(node);  // validates domain, transport, run id (ConfigError)
    o.nodeName = node.name;
    o.startupTimeout = std::chrono::milliseconds(static_cast<long>(node.startupTimeout_s * 1e3));
    o.idleTimeout = std::chrono::milliseconds(static_cast<long>(node.idleTimeout_s * 1e3));
    o.peerTimeout = std::chrono::milliseconds(static_cast<long>(node.peerTimeout_s * 1e3));
    o.answerOn = app::answerThreadOf(node);
    o.checkpointDir = node.checkpointDir;
    app::setupLogging(node.name, node.logLevel);
    thread = std::thread([this, o] { run(o); });
  }

  void run(dds::SolverNodeOptions o) {
    int code = 1;
    std::string reason;
    try {
      app::ExitWatchdog teardown(node.name);  // destroyed after the solver: bounds its teardown
      dds::SolverNode<core::FluidModel> solver(
          std::move(o), [this](const std::string& text, const std::string& name) {
            return makeModel(text, name);
          });
      code = solver.run(stop);
      teardown.arm(code);
      if (code != 0) reason = "the fluid node ended with exit code " + std::to_string(code);
    } catch (const std::exception& e) {
      reason = e.what();
    }
    exitCode = code;
    rendezvous.close(code, reason);
  }

  std::unique_ptr<core::FluidModel> makeModel(const std::string& text, const std::string& name) {
    const auto doc = config::CaseDocument::fromText(text, name);
    const std::vector<std::string> bodies = config::SharedCaseReader::read(doc).train.bodyNames();
    if (bodies.size() != carNames.size()) {
      std::string ours;
      for (const auto& c : carNames) ours += (ours.empty() ? "" : ", ") + c;
      throw config::ConfigError(name + ": train.cars: " + std::to_string(bodies.size()) +
                                " cars, but the OpenFOAM case has " +
                                std::to_string(carNames.size()) + " (" + ours + ")");
    }
    // Channels are named after the case's cars, as fluid_node names them.
    return std::make_unique<RendezvousFluidModel>(rendezvous, loads0, bodies, probeNames, probes0,
                                                  start, restartError);
  }

  app::NodeOptions node;
  StepRendezvous rendezvous;
  std::vector<std::string> carNames;
  std::vector<std::string> probeNames;
  std::vector<double> probes0;
  core::LoadSet loads0;
  TimeFolderCheckpoint start;
  std::string restartError;
  std::atomic<bool> stop{false};
  std::atomic<int> exitCode{-1};
  std::thread thread;
};

CouplingBridge::CouplingBridge(const std::string& arguments,
                               const std::vector<std::string>& carNames,
                               const std::vector<double>& initialLoads,
                               const std::vector<std::string>& probeNames,
                               const std::vector<double>& initialProbes, double timeout_s,
                               const TimeFolderCheckpoint& start)
    : impl_(std::make_unique<Impl>(arguments, carNames, initialLoads, probeNames, initialProbes,
                                   timeout_s, start)) {}

CouplingBridge::~CouplingBridge() {
  abandon();
}

void CouplingBridge::abandon() {
  impl_->rendezvous.abandon();
  // Let the protocol thread report the solver's end to the coupler itself (its wait for the
  // step's loads fails at once); stop it only if it is waiting elsewhere (bounded: 5 s).
  for (int i = 0; i < 500 && impl_->exitCode.load() == -1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  impl_->stop = true;
  if (impl_->thread.joinable()) impl_->thread.join();
}

BridgeCommand CouplingBridge::next() {
  return impl_->rendezvous.take();
}

void CouplingBridge::answer(const std::vector<double>& loads, const std::vector<double>& probes) {
  impl_->rendezvous.answer(loads, probes);
}

void CouplingBridge::answerCheckpoint(const TimeFolderCheckpoint& result) {
  impl_->rendezvous.answerCheckpoint(result);
}

int CouplingBridge::join() {
  if (impl_->thread.joinable()) impl_->thread.join();
  return impl_->exitCode;
}

}  // namespace railcosim::openfoam::bridge
