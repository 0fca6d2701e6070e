#include "dynamics_node/core/vehicle/SperlingWindows.hpp"

#include <algorithm>
#include <cmath>

namespace railcosim::dynamics::vehicle {

SperlingWindows::SperlingWindows(double dt_s, double window_s, RideIndices::Direction direction)
    : dt_s_(dt_s),
      window_(static_cast<std::size_t>(std::max(16.0, std::round(window_s / dt_s)))),
      direction_(direction) {
  buffer_.reserve(window_);  // the whole memory this index needs, up front
}

void SperlingWindows::add(double a) {
  buffer_.push_back(a);
  if (buffer_.size() == window_) {
    maxComplete_ = std::max(maxComplete_, RideIndices::sperling(buffer_, dt_s_, direction_));
    anyComplete_ = true;
    buffer_.clear();  // keeps the capacity
  }
}

double SperlingWindows::result() const {
  double w = maxComplete_;
  const bool lastCounts = buffer_.size() >= 16 && (!anyComplete_ || 2 * buffer_.size() >= window_);
  if (lastCounts) w = std::max(w, RideIndices::sperling(buffer_, dt_s_, direction_));
  return w;
}

void SperlingWindows::saveState(core::StateWriter& out, const std::string& name) const {
  out.put(name + ".buffer", buffer_);
  out.put(name + ".complete", std::vector<double>{maxComplete_, anyComplete_ ? 1.0 : 0.0});
}

void SperlingWindows::restoreState(core::StateReader& in, const std::string& name) {
  std::vector<double> b = in.numbers(name + ".buffer");
  if (b.size() > window_) in.fail("'" + name + ".buffer' is longer than one Sperling window");
  buffer_ = std::move(b);
  const std::vector<double> c = in.numbers(name + ".complete", 2);
  maxComplete_ = c[0];
  anyComplete_ = c[1] != 0.0;
}

}  // namespace railcosim::dynamics::vehicle
