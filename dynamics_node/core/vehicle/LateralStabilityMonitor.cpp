#include "dynamics_node/core/vehicle/LateralStabilityMonitor.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace railcosim::dynamics::vehicle {

LateralStabilityMonitor::LateralStabilityMonitor(double dt_s, double limit_m_s2)
    : limit_(limit_m_s2) {
  if (ButterworthLowPass::applies(10.0, dt_s)) filter_.emplace(10.0, dt_s, 2);
}

void LateralStabilityMonitor::add(double a) {
  // The filter starts in the steady state of the first sample.
  const double y = filter_ ? filter_->add(a) : a;
  s_.maxFiltered_m_s2 = std::max(s_.maxFiltered_m_s2, std::fabs(y));
  if (started_) {
    // Half-wave peaks between zero crossings of the filtered signal.
    peak_ = std::max(peak_, std::fabs(y));
    if ((y >= 0.0) != (prevY_ >= 0.0)) {
      run_ = peak_ >= limit_ ? run_ + 1 : 0;
      s_.longestRun = std::max(s_.longestRun, run_);
      peak_ = 0.0;
    }
  }
  prevY_ = y;
  started_ = true;
  s_.stable = s_.longestRun < 6;
}

void LateralStabilityMonitor::saveState(core::StateWriter& out, const std::string& name) const {
  if (filter_) filter_->saveState(out, name + ".filter");
  out.put(name, std::vector<double>{started_ ? 1.0 : 0.0, prevY_, peak_, static_cast<double>(run_),
                                    s_.maxFiltered_m_s2, static_cast<double>(s_.longestRun),
                                    s_.stable ? 1.0 : 0.0});
}

void LateralStabilityMonitor::restoreState(core::StateReader& in, const std::string& name) {
  if (filter_) filter_->restoreState(in, name + ".filter");
  const std::vector<double> v = in.numbers(name, 7);
  started_ = v[0] != 0.0;
  prevY_ = v[1];
  peak_ = v[2];
  run_ = static_cast<int>(v[3]);
  s_.maxFiltered_m_s2 = v[4];
  s_.longestRun = static_cast<int>(v[5]);
  s_.stable = v[6] != 0.0;
}

}  // namespace railcosim::dynamics::vehicle
