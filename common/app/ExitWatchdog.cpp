#include "common/app/ExitWatchdog.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <utility>

namespace railcosim::app {

ExitWatchdog::ExitWatchdog(std::string program, std::chrono::milliseconds limit)
    : program_(std::move(program)), limit_(limit) {}

ExitWatchdog::~ExitWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    disarmed_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void ExitWatchdog::arm(int status) {
  if (thread_.joinable()) return;
  thread_ = std::thread([this, status] { watch(status); });
}

void ExitWatchdog::watch(int status) {
  // The line is formatted before the wait: when the bound runs out, nothing is allocated.
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: error: the process did not end within %.1f s after its run ended (pid %ld; "
                "stalled in the DDS teardown, docs/protocol.md section 5); exiting with status %d "
                "without it\n",
                program_.c_str(), static_cast<double>(limit_.count()) / 1e3,
                static_cast<long>(::getpid()), status);
  std::unique_lock<std::mutex> lock(mutex_);
  if (cv_.wait_for(lock, limit_, [this] { return disarmed_; })) return;
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, line, std::strlen(line));
  ::_exit(status);
}

}  // namespace railcosim::app
