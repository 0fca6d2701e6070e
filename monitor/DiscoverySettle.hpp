#pragma once

#include <chrono>
#include <utility>

namespace railcosim::monitor {

/// The discovery wait before the first report of `topics` and `nodes` (docs/monitor.md): a
/// monitor that has just joined discovers the run's participants one after another, so the first
/// report waits until what it counts (matched writers per topic, node rows) has not changed for a
/// quiet period, or until a cap. observe() the count on every poll; settled() says when to go.
template <class T>
class DiscoverySettle {
 public:
  using Clock = std::chrono::steady_clock;

  /// initial: the count before the first poll; a first poll that differs starts a quiet period.
  DiscoverySettle(T initial, Clock::duration quiet)
      : last_(std::move(initial)), quiet_(quiet), changed_(Clock::now()) {}

  void observe(const T& count, Clock::time_point now) {
    if (count != last_) {
      last_ = count;
      changed_ = now;
    }
  }
  /// No change for the quiet period, or now at or past cap.
  bool settled(Clock::time_point now, Clock::time_point cap) const {
    return now >= changed_ + quiet_ || now >= cap;
  }

 private:
  T last_;
  Clock::duration quiet_;
  Clock::time_point changed_;
};

}  // namespace railcosim::monitor
