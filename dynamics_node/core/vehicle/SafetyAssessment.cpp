#include "dynamics_node/core/vehicle/SafetyAssessment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace railcosim::dynamics::vehicle {
namespace {

std::size_t windowLength(double dt_s, double speed_mps) {
  const double travel = std::fabs(speed_mps) * dt_s;  // m per sample
  if (!(travel > 0.0)) return 1;
  return std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(SafetyAssessment::kWindow_m / travel)));
}

}  // namespace

SafetyAssessment::SafetyAssessment(double dt_s, double speed_mps,
                                   const std::array<double, 8>& staticWheelLoad_N)
    : dt_s_(dt_s),
      static_N_(staticWheelLoad_N),
      filter_(ButterworthLowPass::applies(kCutoff_Hz, dt_s)),
      minLoad_(1e300) {
  if (filter_) {
    for (int i = 0; i < 16; ++i) lowPass_.emplace_back(kCutoff_Hz, dt_s);
  }
  const std::size_t n = windowLength(dt_s, speed_mps);
  ratio_.assign(8, SlidingMean(n));
  sumY_.assign(4, SlidingMean(n));
}

void SafetyAssessment::setSpeed(double speed_mps) {
  const std::size_t n = windowLength(dt_s_, speed_mps);
  ratio_.assign(8, SlidingMean(n));
  sumY_.assign(4, SlidingMean(n));
}

double SafetyAssessment::filtered(std::size_t i, double x) {
  return filter_ ? lowPass_[i].add(x) : x;
}

void SafetyAssessment::add(const std::array<double, 8>& lateral_N,
                           const std::array<double, 8>& vertical_N) {
  ++samples_;
  std::array<double, 8> y{}, q{};
  for (std::size_t w = 0; w < 8; ++w) {
    y[w] = filtered(w, lateral_N[w]);
    q[w] = filtered(8 + w, vertical_N[w]);
    maxUnloading_ = std::max(maxUnloading_, (static_N_[w] - q[w]) / static_N_[w]);
    minLoad_ = std::min(minLoad_, q[w]);
    // A wheel in the air (Q <= 1 N) counts as Y/1 N, as the instantaneous quotient does.
    if (ratio_[w].add(y[w] / std::max(q[w], 1.0))) {
      maxRatio_ = std::max(maxRatio_, std::fabs(ratio_[w].mean()));
    }
  }
  for (std::size_t ws = 0; ws < 4; ++ws) {
    if (sumY_[ws].add(y[2 * ws] + y[2 * ws + 1])) {
      maxSumY_ = std::max(maxSumY_, std::fabs(sumY_[ws].mean()));
    }
  }
}

SafetyAssessment::Result SafetyAssessment::result() const {
  Result r;
  r.derailmentQuotient2m = maxRatio_;
  r.wheelsetLateralForce2m_N = maxSumY_;
  r.unloadingRatio = maxUnloading_;
  r.minWheelLoad_N = samples_ > 0 ? minLoad_ : 0.0;
  return r;
}

void SafetyAssessment::saveState(core::StateWriter& out, const std::string& name) const {
  for (std::size_t i = 0; i < lowPass_.size(); ++i) {
    lowPass_[i].saveState(out, name + ".lowpass" + std::to_string(i));
  }
  for (std::size_t i = 0; i < ratio_.size(); ++i) {
    ratio_[i].saveState(out, name + ".ratio" + std::to_string(i));
  }
  for (std::size_t i = 0; i < sumY_.size(); ++i) {
    sumY_[i].saveState(out, name + ".sum_y" + std::to_string(i));
  }
  out.put(name + ".maxima", std::vector<double>{maxRatio_, maxSumY_, maxUnloading_, minLoad_,
                                                static_cast<double>(samples_)});
}

void SafetyAssessment::restoreState(core::StateReader& in, const std::string& name) {
  for (std::size_t i = 0; i < lowPass_.size(); ++i) {
    lowPass_[i].restoreState(in, name + ".lowpass" + std::to_string(i));
  }
  for (std::size_t i = 0; i < ratio_.size(); ++i) {
    ratio_[i].restoreState(in, name + ".ratio" + std::to_string(i));
  }
  for (std::size_t i = 0; i < sumY_.size(); ++i) {
    sumY_[i].restoreState(in, name + ".sum_y" + std::to_string(i));
  }
  const std::vector<double> m = in.numbers(name + ".maxima", 5);
  maxRatio_ = m[0];
  maxSumY_ = m[1];
  maxUnloading_ = m[2];
  minLoad_ = m[3];
  samples_ = static_cast<long>(m[4]);
}

}  // namespace railcosim::dynamics::vehicle
