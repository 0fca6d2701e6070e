#pragma once

#include <chrono>
#include <cstdio>
#include <memory>

#include "coupler_node/core/CouplerSettings.hpp"
#include "coupler_node/core/StepReport.hpp"

namespace railcosim::coupler::dds {

/// Progress of the time loop: a live line on the terminal (at most every 0.25 s, if asked for
/// and there is one, even when stderr is piped into a log) and a plain log line every
/// progressInterval_s; both after the last step too. Rates count this process's steps (from
/// `firstStep` on a restart). Constructed when the loop starts.
class ProgressLine {
 public:
  ProgressLine(const core::CouplerSettings& settings, bool toTerminal, unsigned firstStep,
               unsigned steps);
  /// After accepted step n.
  void report(unsigned n, const core::StepReport& r);

 private:
  using Clock = std::chrono::steady_clock;
  void printBar(unsigned n, const core::StepReport& r);
  void logLine(unsigned n, const core::StepReport& r);

  const core::CouplerSettings& settings_;
  unsigned firstStep_;
  unsigned steps_;
  Clock::time_point lastProgress_;
  Clock::time_point lastBar_;
  std::unique_ptr<FILE, int (*)(FILE*)> ttyFile_;
  FILE* bar_ = nullptr;  ///< stderr, the terminal, or none
  Clock::time_point loopStart_;
};

}  // namespace railcosim::coupler::dds
