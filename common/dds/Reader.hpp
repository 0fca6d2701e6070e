#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "common/dds/DdsError.hpp"
#include "common/dds/Inbox.hpp"
#include "common/dds/Participant.hpp"

namespace railcosim::dds {

/// RAII typed DataReader that queues every valid sample and notifies an Inbox.
///
/// The DDS listener thread moves samples into the queue; the owner's main thread takes them with
/// takeFirst()/takeAll(). The queue is bounded (oldest dropped, counted in dropped()).
///
/// An optional direct handler sees every sample first, on the listener thread; if it returns
/// true it has consumed the sample (it is not queued). dds::SolverNode uses it to answer a
/// sub-iteration without a thread hand-off (docs/decisions.md §9); the handler must not block.
///
/// Every queued sample keeps its sender (the writer's GUID; its prefix names the writer's
/// participant). An optional gate judges each sample by its sender before the direct handler
/// and the queue, under the queue's lock; a refused sample is dropped and counted in refused().
/// Because the gate runs under that lock, a caller that changes what the gate admits and then
/// calls discardFrom() leaves no refused sender in the queue (docs/security.md §2).
template <class T>
class Reader final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using DirectHandler = std::function<bool(const T&)>;
  using Sender = eprosima::fastrtps::rtps::GUID_t;
  using Gate = std::function<bool(const T&, const Sender&)>;
  /// A queued sample and the writer it came from.
  struct Received {
    T sample;
    Sender sender;
  };

  Reader(Participant& participant, const std::string& name, TopicKind kind, Inbox& inbox,
         DirectHandler direct = {}, Gate gate = {}, std::size_t maxQueued = 4096)
      : participant_(participant),
        name_(name),
        inbox_(inbox),
        direct_(std::move(direct)),
        gate_(std::move(gate)),
        maxQueued_(maxQueued) {
    reader_ = participant_.subscriber()->create_datareader(participant_.topic<T>(name),
                                                           participant_.readerQos(kind), this);
    if (reader_ == nullptr) throw DdsError("cannot create a reader on " + name);
  }
  ~Reader() override {
    reader_->set_listener(nullptr);
    participant_.subscriber()->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Removes and returns the oldest queued sample for which pred(sample) is true.
  template <class Pred>
  std::optional<T> takeFirst(Pred pred) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = queue_.begin(); it != queue_.end(); ++it) {
      if (pred(it->sample)) {
        T out = std::move(it->sample);
        queue_.erase(it);
        return out;
      }
    }
    return std::nullopt;
  }
  /// Removes and returns the oldest queued sample with its sender.
  std::optional<Received> takeNextReceived() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return std::nullopt;
    Received out = std::move(queue_.front());
    queue_.pop_front();
    return out;
  }
  std::vector<Received> takeAllReceived() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Received> out(std::make_move_iterator(queue_.begin()),
                              std::make_move_iterator(queue_.end()));
    queue_.clear();
    return out;
  }
  /// Drops queued samples whose sender satisfies pred; returns how many.
  template <class Pred>
  std::size_t discardFrom(Pred pred) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto before = queue_.size();
    for (auto it = queue_.begin(); it != queue_.end();) {
      it = pred(it->sender) ? queue_.erase(it) : std::next(it);
    }
    return before - queue_.size();
  }
  /// True if a queued sample satisfies pred (nothing is removed).
  template <class Pred>
  bool any(Pred pred) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& r : queue_) {
      if (pred(r.sample)) return true;
    }
    return false;
  }
  std::optional<T> takeNext() {
    return takeFirst([](const T&) { return true; });
  }
  std::vector<T> takeAll() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<T> out;
    out.reserve(queue_.size());
    for (auto& r : queue_) out.push_back(std::move(r.sample));
    queue_.clear();
    return out;
  }
  /// Drops queued samples for which pred is true; returns how many.
  template <class Pred>
  std::size_t discard(Pred pred) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto before = queue_.size();
    for (auto it = queue_.begin(); it != queue_.end();) {
      it = pred(it->sample) ? queue_.erase(it) : std::next(it);
    }
    return before - queue_.size();
  }
  std::size_t queued() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return queue_.size();
  }
  int matchedWriters() const { return matched_.load(); }
  std::size_t dropped() const { return dropped_.load(); }
  std::size_t received() const { return received_.load(); }
  std::size_t refused() const { return refused_.load(); }
  const std::string& name() const { return name_; }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    bool any = false;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const Sender sender = info.sample_identity.writer_guid() != Sender::unknown()
                                ? info.sample_identity.writer_guid()
                                : eprosima::fastrtps::rtps::iHandle2GUID(info.publication_handle);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (gate_ && !gate_(sample, sender)) {
          ++refused_;
          continue;
        }
      }
      if (direct_ && direct_(sample)) {
        ++received_;
        continue;
      }
      std::lock_guard<std::mutex> lock(mutex_);
      if (gate_ && !gate_(sample, sender)) {  // what the gate admits may have changed meanwhile
        ++refused_;
        continue;
      }
      if (queue_.size() >= maxQueued_) {
        queue_.pop_front();
        ++dropped_;
      }
      queue_.push_back(Received{sample, sender});
      ++received_;
      any = true;
    }
    if (any) inbox_.notify();
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    matched_.store(s.current_count);
    inbox_.notify();
  }

  Participant& participant_;
  std::string name_;
  Inbox& inbox_;
  const DirectHandler direct_;
  const Gate gate_;
  std::size_t maxQueued_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  mutable std::mutex mutex_;
  std::deque<Received> queue_;
  std::atomic<int> matched_{0};
  std::atomic<std::size_t> dropped_{0};
  std::atomic<std::size_t> received_{0};
  std::atomic<std::size_t> refused_{0};
};

}  // namespace railcosim::dds
