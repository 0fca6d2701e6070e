#pragma once

namespace railcosim::coupler::dds {

/// Exit codes of coupler_node (docs/protocol.md §6). ResultsWriteFailed is sysexits' EX_IOERR.
enum class CouplerExit : int {
  Finished = 0,
  Aborted = 1,
  ConfigError = 2,
  ResultsWriteFailed = 74,
  Interrupted = 130
};

}  // namespace railcosim::coupler::dds
