#pragma once

#include <string>

#include "coupler_node/core/CouplerSettings.hpp"

namespace railcosim::coupler::core {

/// Watches the residual of the sub-iterations of one step and says when they diverge: a
/// non-finite residual, a residual above growthFactor times the smallest of the step, or
/// growthIterations consecutive increases.
class DivergenceMonitor {
 public:
  explicit DivergenceMonitor(DivergenceSettings settings) : settings_(settings) {}
  void beginStep();
  /// Feeds the residual norm of sub-iteration k; returns true when diverged (reason() says why).
  bool diverged(double residual);
  const std::string& reason() const { return reason_; }

 private:
  DivergenceSettings settings_;
  double smallest_ = 0.0;
  double first_ = 0.0;
  double last_ = 0.0;
  int increases_ = 0;
  int count_ = 0;
  std::string reason_;
};

}  // namespace railcosim::coupler::core
