#include "coupler_node/dds/ProgressLine.hpp"

#include <unistd.h>

#include <algorithm>

#include <spdlog/spdlog.h>

namespace railcosim::coupler::dds {
namespace {

double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

ProgressLine::ProgressLine(const core::CouplerSettings& settings, bool toTerminal,
                           unsigned firstStep, unsigned steps)
    : settings_(settings),
      firstStep_(firstStep),
      steps_(steps),
      lastProgress_(Clock::now()),
      lastBar_(Clock::now()),
      ttyFile_(nullptr, &std::fclose) {
  if (toTerminal) {
    if (isatty(STDERR_FILENO) == 1) {
      bar_ = stderr;
    } else {
      ttyFile_.reset(std::fopen("/dev/tty", "w"));
      bar_ = ttyFile_.get();
    }
  }
  loopStart_ = Clock::now();
}

void ProgressLine::report(unsigned n, const core::StepReport& r) {
  if (bar_ != nullptr && (seconds(Clock::now() - lastBar_) >= 0.25 || n + 1 == steps_)) {
    printBar(n, r);
  }
  if (seconds(Clock::now() - lastProgress_) >= settings_.progressInterval_s || n + 1 == steps_) {
    logLine(n, r);
  }
}

void ProgressLine::printBar(unsigned n, const core::StepReport& r) {
  lastBar_ = Clock::now();
  const double elapsed = seconds(lastBar_ - loopStart_);
  const double rate = (n + 1 - firstStep_) / std::max(elapsed, 1e-9);
  std::fprintf(bar_,
               "\r  t = %.3f / %.3f s  %5.1f %%  %6.0f steps/s  ETA %6.1f s  "
               "sub-iterations %u%s   ",
               r.time_s, settings_.t_end_s, 100.0 * (n + 1) / steps_, rate, (steps_ - n - 1) / rate,
               r.iterations, n + 1 == steps_ ? "\n" : "");
  std::fflush(bar_);
}

void ProgressLine::logLine(unsigned n, const core::StepReport& r) {
  lastProgress_ = Clock::now();
  const double elapsed = seconds(lastProgress_ - loopStart_);
  const double rate = (n + 1 - firstStep_) / std::max(elapsed, 1e-9);
  spdlog::info(
      "t = {:.4f} / {:.4f} s ({:.0f} %), step {}/{}, {:.0f} steps/s, ETA {:.1f} s, "
      "last step {} sub-iterations{}",
      r.time_s, settings_.t_end_s, 100.0 * (n + 1) / steps_, n + 1, steps_, rate,
      (steps_ - n - 1) / rate, r.iterations, r.converged ? "" : " (not converged)");
}

}  // namespace railcosim::coupler::dds
