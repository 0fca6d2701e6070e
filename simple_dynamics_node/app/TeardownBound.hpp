#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace simple_dynamics::app {

/// Bounds the DDS teardown at the end of the node (docs/writing-a-node.md, "Ending"): declared
/// before the protocol adapter, started with the exit status once the run has ended. If the
/// adapter's destruction (the Fast DDS participant and its endpoints) has not finished within
/// the limit, one line goes to stderr and the process ends with that status; destroying the
/// bound cancels it.
class TeardownBound {
 public:
  explicit TeardownBound(std::chrono::milliseconds limit) : limit_(limit) {}
  ~TeardownBound();
  TeardownBound(const TeardownBound&) = delete;
  TeardownBound& operator=(const TeardownBound&) = delete;

  void start(int status);

 private:
  std::chrono::milliseconds limit_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool cancelled_ = false;
  std::thread thread_;
};

}  // namespace simple_dynamics::app
