#pragma once

#include <chrono>
#include <filesystem>

#include "dds/NodeParticipant.hpp"

namespace simple_dynamics::dds {

/// Options of the node's protocol adapter (ProtocolAdapter).
struct AdapterOptions {
  ParticipantOptions participant;
  std::chrono::milliseconds startupTimeout{60000};  ///< waiting for the case
  std::chrono::milliseconds idleTimeout{600000};    ///< waiting for the coupler's next command
  std::chrono::milliseconds peerTimeout{2500};      ///< coupler heartbeat silence = coupler lost
  std::filesystem::path checkpointDir = "checkpoints";  ///< state files: <dir>/<node name>/
};

}  // namespace simple_dynamics::dds
