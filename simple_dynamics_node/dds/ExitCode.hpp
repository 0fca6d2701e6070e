#pragma once

namespace simple_dynamics::dds {

/// Exit codes of a solver node (docs/protocol.md §6).
enum class ExitCode : int {
  Finished = 0,
  ConfigError = 2,
  Aborted = 3,
  CouplerLost = 4,
  Timeout = 5,
  Rejected = 6,
  Interrupted = 130,
};

}  // namespace simple_dynamics::dds
