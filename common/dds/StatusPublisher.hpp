#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "Railcosim.h"
#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"

namespace railcosim::dds {

/// Publishes this node's NodeStatus on railcosim/status: at once on every state change and as a
/// heartbeat every period from its own thread, so a node busy computing still shows it is alive.
class StatusPublisher {
 public:
  /// awaitLastDelivery: the destructor waits (at most 1 s) until the matched readers have the
  /// last state — for the coupler and the solver nodes, whose peers wait for it; the monitor,
  /// whose state nobody waits for, passes false.
  StatusPublisher(Participant& participant, const std::string& node, msg::NodeRole role,
                  std::chrono::milliseconds period = std::chrono::milliseconds(500),
                  bool awaitLastDelivery = true);
  /// Stops the heartbeat; the last state (FINISHED, ABORTED, FAILED…) is written again if its
  /// write failed, and (awaitLastDelivery) its delivery to the matched reliable readers (the
  /// coupler waits for it) is awaited for at most a second — also when a matched reader has died
  /// and its lease has not yet expired — so a node that exits at once does not leave its peers
  /// waiting.
  ~StatusPublisher();
  StatusPublisher(const StatusPublisher&) = delete;
  StatusPublisher& operator=(const StatusPublisher&) = delete;

  /// Changes the state (and message) and publishes immediately.
  void set(msg::NodeState state, const std::string& message = {});
  /// Records the step/iteration worked on; goes out with the next heartbeat.
  void progress(std::uint32_t step, std::uint32_t iteration, double time_s);
  msg::NodeState state() const;

 private:
  bool publishLocked();
  void loop();

  Writer<msg::NodeStatus> writer_;
  msg::NodeStatus status_;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  bool lastWriteFailed_ = false;
  bool awaitLastDelivery_ = true;
  std::thread thread_;
};

}  // namespace railcosim::dds
