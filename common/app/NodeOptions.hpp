#pragma once

#include <atomic>
#include <string>

#include <CLI/CLI.hpp>

#include "common/dds/AnswerThread.hpp"
#include "common/dds/DdsSettings.hpp"

namespace railcosim::app {

/// Command-line options every node shares (docs/protocol.md "Starting a node").
struct NodeOptions {
  std::string name;               ///< node name on railcosim/status
  std::string runId;              ///< run id = DDS partition
  int domain = 0;                 ///< DDS domain id
  std::string transport = "shm";  ///< shm | udp | ds
  std::string discoveryServer = "127.0.0.1:11811";
  std::string profiles;               ///< XML profiles file (default: the repository's)
  std::string logLevel = "info";      ///< trace | debug | info | warn | error
  double startupTimeout_s = 60.0;     ///< waiting for the case / for peers
  double idleTimeout_s = 600.0;       ///< waiting for the coupler's next command
  double peerTimeout_s = 2.5;         ///< heartbeat silence after which a peer counts as lost
  std::string answerOn = "listener";  ///< thread that answers a sub-iteration: listener | main
  std::string checkpointDir = "checkpoints";  ///< where checkpoint state files go (restart)
  std::string security;  ///< DDS-Security folder (make_security.sh); empty = plain
  std::string identity;  ///< identity in that folder; empty = the node's role (set by the main)
};

/// Adds the shared options to app; defaults come from RAILCOSIM_RUN_ID / RAILCOSIM_DOMAIN /
/// RAILCOSIM_TRANSPORT when set. runIdRequired: the option must be given (or the variable set).
void addNodeOptions(CLI::App& app, NodeOptions& options, const std::string& defaultName,
                    bool runIdRequired);

/// Adds the options of the fluid and dynamics roles (dds::SolverNode), e.g. --answer-on.
void addSolverNodeOptions(CLI::App& app, NodeOptions& options);

/// Validates the parsed options (throws config::ConfigError) and builds the DDS settings.
dds::DdsSettings toDdsSettings(const NodeOptions& options);

/// The validated --answer-on of a solver node (throws config::ConfigError naming the option).
dds::AnswerThread answerThreadOf(const NodeOptions& options);

/// Sets up spdlog with the node name in every line; throws on an unknown level.
void setupLogging(const std::string& nodeName, const std::string& level);

/// Installs SIGINT/SIGTERM handlers that only set the returned flag.
const std::atomic<bool>& installStopSignals();

}  // namespace railcosim::app
