#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "common/dds/Participant.hpp"
#include "common/dds/StatusPublisher.hpp"
#include "monitor/MonitorOptions.hpp"

namespace railcosim::monitor {

/// The monitor's presence in a run: its participant (partition of --run-id, wildcards allowed)
/// and its own NodeStatus (ROLE_MONITOR, so `nodes` lists it; the coupler and the solver nodes
/// ignore that role). Under DDS-Security the monitor identity may only read: then it has no
/// status of its own (docs/security.md §3).
class MonitorSession {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kPoll{50};

  explicit MonitorSession(const MonitorOptions& options);
  ~MonitorSession();
  MonitorSession(const MonitorSession&) = delete;
  MonitorSession& operator=(const MonitorSession&) = delete;

  dds::Participant& participant() { return participant_; }
  /// The monitor's own node name on railcosim/status (its own samples are not news).
  const std::string& nodeName() const { return participant_.nodeName(); }

  /// Sleeps until deadline or until ready() is true, checked every 50 ms, as is the stop flag.
  template <class Pred>
  void waitUntil(Clock::time_point deadline, const std::atomic<bool>& stop, Pred ready) {
    while (!stop.load() && !ready() && Clock::now() < deadline) {
      std::this_thread::sleep_until(std::min(deadline, Clock::now() + kPoll));
    }
  }
  void waitUntil(Clock::time_point deadline, const std::atomic<bool>& stop) {
    waitUntil(deadline, stop, [] { return false; });
  }

 private:
  dds::Participant participant_;
  std::unique_ptr<dds::StatusPublisher> status_;  ///< null where the identity may not publish
};

}  // namespace railcosim::monitor
