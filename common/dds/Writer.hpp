#pragma once

#include <atomic>
#include <chrono>
#include <string>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>

#include "common/dds/DdsError.hpp"
#include "common/dds/Participant.hpp"

namespace railcosim::dds {

/// RAII typed DataWriter of topic `name` with the QoS of its TopicKind.
template <class T>
class Writer final : public eprosima::fastdds::dds::DataWriterListener {
 public:
  Writer(Participant& participant, const std::string& name, TopicKind kind)
      : participant_(participant), name_(name) {
    writer_ = participant_.publisher()->create_datawriter(participant_.topic<T>(name),
                                                          participant_.writerQos(kind), this);
    if (writer_ == nullptr) throw DdsError("cannot create a writer on " + name);
  }
  ~Writer() override {
    writer_->set_listener(nullptr);
    participant_.publisher()->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Publishes a sample; throws DdsError if the middleware refuses it (e.g. history full).
  void write(const T& sample) {
    if (!writer_->write(const_cast<T*>(&sample))) throw DdsError("write failed on " + name_);
  }
  /// Blocks until every matched reliable reader has acknowledged every sample written, or the
  /// timeout passes; true if they all did.
  bool waitForAcknowledgments(std::chrono::milliseconds timeout) {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
    const eprosima::fastrtps::Duration_t t(static_cast<int32_t>(ns / 1000000000),
                                           static_cast<uint32_t>(ns % 1000000000));
    return writer_->wait_for_acknowledgments(t) == ReturnCode_t::RETCODE_OK;
  }
  int matchedReaders() const { return matched_.load(); }
  const std::string& name() const { return name_; }

 private:
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    matched_.store(s.current_count);
  }

  Participant& participant_;
  std::string name_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::atomic<int> matched_{0};
};

}  // namespace railcosim::dds
