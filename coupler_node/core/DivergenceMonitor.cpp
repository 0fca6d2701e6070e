#include "coupler_node/core/DivergenceMonitor.hpp"

#include <cmath>
#include <sstream>

namespace railcosim::coupler::core {

void DivergenceMonitor::beginStep() {
  count_ = 0;
  increases_ = 0;
  reason_.clear();
}

bool DivergenceMonitor::diverged(double residual) {
  std::ostringstream os;
  if (!std::isfinite(residual)) {
    os << "the residual is not finite at sub-iteration " << count_;
    reason_ = os.str();
    return true;
  }
  if (count_ == 0) {
    smallest_ = first_ = residual;
  } else {
    increases_ = residual > last_ ? increases_ + 1 : 0;
    if (residual < smallest_) smallest_ = residual;
  }
  last_ = residual;
  ++count_;
  if (smallest_ > 0.0 && residual > settings_.growthFactor * smallest_) {
    os << "the residual grew to " << residual << ", more than " << settings_.growthFactor
       << " times the smallest of the step (" << smallest_ << ")";
    reason_ = os.str();
    return true;
  }
  if (increases_ >= settings_.growthIterations) {
    os << "the residual grew in " << increases_ << " consecutive sub-iterations (from " << first_
       << " to " << residual << ")";
    reason_ = os.str();
    return true;
  }
  return false;
}

}  // namespace railcosim::coupler::core
