#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "common/dds/DdsError.hpp"
#include "common/dds/MessageTraits.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/TopicKind.hpp"

namespace railcosim::monitor {

using SystemTime = std::chrono::system_clock::time_point;

/// A sample with the time its writer wrote it (the publisher's clock) and the time it came in.
template <class T>
struct Timed {
  T sample;
  SystemTime written;   ///< source timestamp; history replayed to a late joiner keeps its own
  SystemTime received;  ///< local clock when the listener took it
};

/// How a monitor reader takes part in the run's reliability protocol.
enum class Delivery {
  Reliable,    ///< every sample, with the durable history: echo, and the durable topics
  BestEffort,  ///< volatile, no acknowledgements: the run's writers never wait for the monitor
};

/// RAII DataReader that queues samples with their source timestamps; the owner polls.
///
/// Like dds::Reader<T>, but keeps the SampleInfo times the monitor needs for rates: a reader that
/// joins a run late gets the durable history in one burst, and only the source timestamps tell
/// when those samples were really written. The listener only queues; it notifies nobody, since
/// waking the monitor's main thread for each of thousands of samples per second would take CPU
/// from the run on a small machine (the commands poll every 50-100 ms instead).
template <class T>
class TimedReader final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  TimedReader(dds::Participant& participant, const std::string& name, dds::TopicKind kind,
              Delivery delivery = Delivery::Reliable, std::size_t maxQueued = 8192)
      : participant_(participant), name_(name), maxQueued_(maxQueued) {
    auto qos = participant_.readerQos(kind);
    // The nodes keep one durable sample per writer; the monitor keeps every one it is sent, so
    // that a report is not overwritten before the listener takes it.
    const bool keyed = typename dds::PubSubTypeOf<T>::type().m_isGetKeyDefined;
    qos.history().kind = eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_instances = keyed ? 256 : 1;
    qos.resource_limits().max_samples_per_instance = keyed ? 64 : 4096;
    qos.resource_limits().max_samples = keyed ? 256 * 64 : 4096;
    qos.resource_limits().allocated_samples = 64;
    if (delivery == Delivery::BestEffort) {
      qos.reliability().kind = eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
      qos.durability().kind = eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
    }
    reader_ = participant_.subscriber()->create_datareader(participant_.topic<T>(name), qos, this);
    if (reader_ == nullptr) throw dds::DdsError("cannot create a reader on " + name);
  }
  ~TimedReader() override {
    reader_->set_listener(nullptr);
    participant_.subscriber()->delete_datareader(reader_);
  }
  TimedReader(const TimedReader&) = delete;
  TimedReader& operator=(const TimedReader&) = delete;

  std::vector<Timed<T>> takeAll() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Timed<T>> out(std::make_move_iterator(queue_.begin()),
                              std::make_move_iterator(queue_.end()));
    queue_.clear();
    return out;
  }
  bool empty() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return queue_.empty();
  }
  int matchedWriters() const { return matched_.load(); }
  std::size_t received() const { return received_.load(); }
  std::size_t dropped() const { return dropped_.load(); }
  const std::string& name() const { return name_; }

 private:
  static SystemTime toSystem(const eprosima::fastrtps::rtps::Time_t& t) {
    using namespace std::chrono;
    return SystemTime(
        duration_cast<system_clock::duration>(seconds(t.seconds()) + nanoseconds(t.nanosec())));
  }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const SystemTime now = std::chrono::system_clock::now();
      std::lock_guard<std::mutex> lock(mutex_);
      if (queue_.size() >= maxQueued_) {
        queue_.pop_front();
        ++dropped_;
      }
      queue_.push_back({sample, toSystem(info.source_timestamp), now});
      ++received_;
    }
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    matched_.store(s.current_count);
  }

  dds::Participant& participant_;
  std::string name_;
  std::size_t maxQueued_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  mutable std::mutex mutex_;
  std::deque<Timed<T>> queue_;
  std::atomic<int> matched_{0};
  std::atomic<std::size_t> received_{0};
  std::atomic<std::size_t> dropped_{0};
};

}  // namespace railcosim::monitor
