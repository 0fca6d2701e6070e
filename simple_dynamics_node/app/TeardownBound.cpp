#include "app/TeardownBound.hpp"

#include <unistd.h>

#include <cstdio>

namespace simple_dynamics::app {

TeardownBound::~TeardownBound() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cancelled_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void TeardownBound::start(int status) {
  if (thread_.joinable()) return;
  thread_ = std::thread([this, status] {
    std::unique_lock<std::mutex> lock(mutex_);
    if (cv_.wait_for(lock, limit_, [this] { return cancelled_; })) return;
    std::fprintf(stderr,
                 "simple_dynamics_node: error: the DDS teardown did not end within %lld ms; "
                 "exiting with status %d without it\n",
                 static_cast<long long>(limit_.count()), status);
    std::fflush(stderr);
    ::_exit(status);
  });
}

}  // namespace simple_dynamics::app
