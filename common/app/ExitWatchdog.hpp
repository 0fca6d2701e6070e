#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace railcosim::app {

/// Bounds the teardown of a process whose outcome is already decided (docs/protocol.md §5).
///
/// Declared before a node's DDS endpoints (so that it is destroyed after them) and armed once
/// the run has ended and everything the node must write is on disk. Fast DDS 2.9 can deadlock
/// while a participant, writer or reader is deleted (its event thread and the deleting thread
/// wait on each other; reported upstream: eProsima/Fast-DDS issues 4026, 6193 and 6502), and a
/// process stuck there would hold up run_case.sh, a test or a cluster job forever. If the
/// watchdog is still armed `limit` after arm(), its thread writes one line to stderr naming the
/// program and its pid and ends the process with the run's status (_exit: no destructors and no
/// atexit handlers, since it is the teardown that hangs). Destroying it disarms it.
class ExitWatchdog {
 public:
  /// The default bound: a participant's teardown takes well under 1 s, also under load.
  static constexpr std::chrono::milliseconds kDefaultLimit{10000};

  explicit ExitWatchdog(std::string program, std::chrono::milliseconds limit = kDefaultLimit);
  ~ExitWatchdog();
  ExitWatchdog(const ExitWatchdog&) = delete;
  ExitWatchdog& operator=(const ExitWatchdog&) = delete;

  /// Starts the bound, with `status` the exit status if it runs out. Once only: a second call
  /// changes nothing (the outcome is decided once).
  void arm(int status);

  bool armed() const { return thread_.joinable(); }

 private:
  void watch(int status);

  std::string program_;
  std::chrono::milliseconds limit_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool disarmed_ = false;
  std::thread thread_;
};

}  // namespace railcosim::app
