#pragma once

namespace railcosim::dds {

/// Exit codes of the solver nodes (docs/protocol.md).
enum class NodeExit : int {
  Finished = 0,
  ConfigError = 2,
  Aborted = 3,
  CouplerLost = 4,
  Timeout = 5,
  SampleRejected = 6,
  Interrupted = 130,
};

}  // namespace railcosim::dds
