#pragma once

#include <chrono>

#include "common/app/ExitWatchdog.hpp"
#include "common/app/NodeOptions.hpp"
#include "common/app/ReportErrors.hpp"
#include "common/dds/SolverNode.hpp"

namespace railcosim::app {

/// Runs a solver node in DDS mode with parsed options: logging, signals, the protocol adapter,
/// and user/setup errors turned into a one-line message and an exit code (docs/protocol.md).
template <class Model>
int runSolverNode(const NodeOptions& node, typename dds::SolverNode<Model>::Factory factory) {
  return reportErrors(node.name, [&] {
    setupLogging(node.name, node.logLevel);
    dds::SolverNodeOptions o;
    NodeOptions withRole = node;
    if (withRole.identity.empty()) {
      withRole.identity = dds::toString(dds::SolverNode<Model>::Traits::kRole);
    }
    o.dds = toDdsSettings(withRole);
    o.nodeName = node.name;
    o.startupTimeout = std::chrono::milliseconds(static_cast<long>(node.startupTimeout_s * 1e3));
    o.idleTimeout = std::chrono::milliseconds(static_cast<long>(node.idleTimeout_s * 1e3));
    o.peerTimeout = std::chrono::milliseconds(static_cast<long>(node.peerTimeout_s * 1e3));
    o.answerOn = answerThreadOf(node);
    o.checkpointDir = node.checkpointDir;
    ExitWatchdog teardown(node.name);  // destroyed after the solver: bounds its DDS teardown
    dds::SolverNode<Model> solver(std::move(o), std::move(factory));
    const int code = solver.run(installStopSignals());
    teardown.arm(code);
    return code;
  });
}

}  // namespace railcosim::app
