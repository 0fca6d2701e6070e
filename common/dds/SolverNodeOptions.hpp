#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "common/dds/AnswerThread.hpp"
#include "common/dds/DdsSettings.hpp"

namespace railcosim::dds {

/// Options of a solver node's protocol adapter.
struct SolverNodeOptions {
  DdsSettings dds;
  std::string nodeName;
  std::chrono::milliseconds startupTimeout{60000};  ///< waiting for the case
  std::chrono::milliseconds idleTimeout{600000};    ///< waiting for the coupler's next command
  std::chrono::milliseconds peerTimeout{2500};      ///< coupler heartbeat silence = coupler lost
  AnswerThread answerOn = AnswerThread::Listener;
  /// Where this node writes its checkpoint state files (docs/restart.md): <dir>/<node>/.
  std::filesystem::path checkpointDir = "checkpoints";
};

}  // namespace railcosim::dds
