#include "dynamics_node/core/vehicle/SlidingMean.hpp"

#include <algorithm>
#include <stdexcept>

namespace railcosim::dynamics::vehicle {

SlidingMean::SlidingMean(std::size_t length) : window_(length, 0.0) {
  if (length == 0) throw std::invalid_argument("SlidingMean: the window needs at least 1 sample");
}

bool SlidingMean::add(double x) {
  const double old = window_[next_];
  window_[next_] = x;
  next_ = (next_ + 1) % window_.size();
  if (count_ < window_.size()) {
    ++count_;
    sum_ += x;
  } else {
    sum_ += x - old;
  }
  if (next_ == 0) {
    sum_ = 0.0;
    for (std::size_t i = 0; i < std::min(count_, window_.size()); ++i) sum_ += window_[i];
  }
  return full();
}

double SlidingMean::mean() const {
  const std::size_t n = std::min(count_, window_.size());
  return n > 0 ? sum_ / static_cast<double>(n) : 0.0;
}

void SlidingMean::saveState(core::StateWriter& out, const std::string& name) const {
  std::vector<double> v{static_cast<double>(next_), static_cast<double>(count_), sum_};
  v.insert(v.end(), window_.begin(), window_.end());
  out.put(name, v);
}

void SlidingMean::restoreState(core::StateReader& in, const std::string& name) {
  const std::vector<double> v = in.numbers(name, static_cast<long>(3 + window_.size()));
  next_ = static_cast<std::size_t>(v[0]);
  count_ = static_cast<std::size_t>(v[1]);
  sum_ = v[2];
  std::copy(v.begin() + 3, v.end(), window_.begin());
  if (next_ >= window_.size()) in.fail(name + ": window position out of range");
}

}  // namespace railcosim::dynamics::vehicle
