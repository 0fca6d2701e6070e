#include "common/dds/StatusPublisher.hpp"

#include <unistd.h>

#include <spdlog/spdlog.h>

#include "common/dds/TopicNames.hpp"

namespace railcosim::dds {

StatusPublisher::StatusPublisher(Participant& participant, const std::string& node,
                                 msg::NodeRole role, std::chrono::milliseconds period,
                                 bool awaitLastDelivery)
    : writer_(participant, topic::kStatus, TopicKind::Status),
      period_(period),
      start_(std::chrono::steady_clock::now()),
      awaitLastDelivery_(awaitLastDelivery) {
  status_.node(node);
  status_.role(role);
  status_.state(msg::STATE_STARTING);
  status_.header().run_id(participant.settings().runId);
  char host[64] = {0};
  gethostname(host, sizeof(host) - 1);
  status_.host(host);
  status_.pid(static_cast<int32_t>(getpid()));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    publishLocked();
  }
  thread_ = std::thread([this] { loop(); });
}

StatusPublisher::~StatusPublisher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
  // No other thread writes now. A failed write of the final state is retried (bounded), then
  // its delivery is awaited (bounded): the coupler waits for every node's FINISHED.
  for (int attempt = 0; attempt < 5 && lastWriteFailed_; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    publishLocked();
  }
  if (awaitLastDelivery_ && !writer_.waitForAcknowledgments(std::chrono::milliseconds(1000)))
    spdlog::debug("status: the last status was not acknowledged by every reader within 1 s");
}

void StatusPublisher::set(msg::NodeState state, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_.state(state);
  status_.message(message.size() > 1000 ? message.substr(0, 1000) : message);
  publishLocked();
}

void StatusPublisher::progress(std::uint32_t step, std::uint32_t iteration, double time_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_.header().step(step);
  status_.header().iteration(iteration);
  status_.header().time_s(time_s);
}

msg::NodeState StatusPublisher::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_.state();
}

bool StatusPublisher::publishLocked() {
  status_.heartbeat(status_.heartbeat() + 1);
  status_.wall_time_s(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  try {
    writer_.write(status_);
    lastWriteFailed_ = false;
  } catch (const DdsError& e) {
    // The heartbeat writes the state again within a period; the destructor retries at once.
    spdlog::warn("status: {} (written again with the next heartbeat)", e.what());
    lastWriteFailed_ = true;
  }
  return !lastWriteFailed_;
}

void StatusPublisher::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (!cv_.wait_for(lock, period_, [this] { return stop_; })) publishLocked();
  }
}

}  // namespace railcosim::dds
