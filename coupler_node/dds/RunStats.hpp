#pragma once

#include <algorithm>

#include "coupler_node/core/StepReport.hpp"

namespace railcosim::coupler::dds {

/// Statistics of the accepted steps of a run, for run.json, checkpoints and the closing summary.
struct RunStats {
  unsigned accepted = 0;
  unsigned long iterations = 0;
  unsigned maxIterations = 0;
  unsigned notConverged = 0;
  double lastTime_s = 0.0;

  /// Counts one accepted step.
  void add(const core::StepReport& r) {
    ++accepted;
    iterations += r.iterations;
    maxIterations = std::max(maxIterations, r.iterations);
    if (!r.converged) ++notConverged;
    lastTime_s = r.time_s;
  }
  /// Mean sub-iterations per accepted step (0 before the first).
  double meanIterations() const {
    return accepted > 0 ? static_cast<double>(iterations) / accepted : 0.0;
  }
};

}  // namespace railcosim::coupler::dds
