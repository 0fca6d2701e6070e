#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"

namespace railcosim::dynamics::vehicle {

/// Mean of the last N samples, streamed in O(N) memory fixed at construction (the EN 14363 2 m
/// sliding mean of SafetyAssessment). The sum is recomputed from the window every N samples so
/// that rounding does not accumulate over a long run.
class SlidingMean {
 public:
  explicit SlidingMean(std::size_t length);
  /// Adds a sample; true once the window is full (mean() is then the mean of N samples).
  bool add(double x);
  double mean() const;
  bool full() const { return count_ >= window_.size(); }
  std::size_t length() const { return window_.size(); }
  void saveState(core::StateWriter& out, const std::string& name) const;
  void restoreState(core::StateReader& in, const std::string& name);

 private:
  std::vector<double> window_;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  double sum_ = 0.0;
};

}  // namespace railcosim::dynamics::vehicle
