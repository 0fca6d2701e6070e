#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"

namespace railcosim::dynamics::vehicle {

/// Streamed statistics of one signal (Welford's update, Welford 1962 Technometrics 4): count,
/// mean, standard deviation about the mean, max |x| and min x, in O(1) memory.
class RunningStatistic {
 public:
  void add(double x) {
    ++n_;
    const double d = x - mean_;
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (x - mean_);
    maxAbs_ = std::max(maxAbs_, std::fabs(x));
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
  }
  std::int64_t count() const { return n_; }
  double mean() const { return mean_; }
  /// Root mean square about the mean (population), 0 without samples.
  double rmsAboutMean() const { return n_ > 0 ? std::sqrt(m2_ / static_cast<double>(n_)) : 0.0; }
  double maxAbs() const { return maxAbs_; }
  double min() const { return n_ > 0 ? min_ : 0.0; }
  double max() const { return n_ > 0 ? max_ : 0.0; }
  /// Restart: the running sums, bit for bit.
  void saveState(core::StateWriter& out, const std::string& name) const {
    out.put(name, std::vector<double>{static_cast<double>(n_), mean_, m2_, maxAbs_, min_, max_});
  }
  void restoreState(core::StateReader& in, const std::string& name) {
    const std::vector<double> v = in.numbers(name, 6);
    n_ = static_cast<std::int64_t>(v[0]);
    mean_ = v[1];
    m2_ = v[2];
    maxAbs_ = v[3];
    min_ = v[4];
    max_ = v[5];
  }

 private:
  std::int64_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0, maxAbs_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace railcosim::dynamics::vehicle
