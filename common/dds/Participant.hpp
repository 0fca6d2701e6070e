#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>

#include "common/dds/DdsSettings.hpp"
#include "common/dds/MessageTraits.hpp"
#include "common/dds/TopicKind.hpp"

namespace railcosim::dds {

/// One DDS domain participant of a run, with the run's publisher and subscriber (partition
/// "railcosim.<runId>"; a run id of "*" subscribes to every run, for monitors).
///
/// Created from the XML profile the transport selects; owns its topics. Writers and readers
/// (Writer<T>, Reader<T>) are created through it and must be destroyed before it.
class Participant {
 public:
  Participant(const DdsSettings& settings, const std::string& nodeName);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The topic of that name for type T, created (and the type registered) on first use.
  template <class T>
  eprosima::fastdds::dds::Topic* topic(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = topics_.find(name);
    if (it != topics_.end()) return it->second;
    eprosima::fastdds::dds::TypeSupport type(new typename PubSubTypeOf<T>::type());
    return createTopic(name, type);
  }

  eprosima::fastdds::dds::DataWriterQos writerQos(TopicKind kind) const;
  eprosima::fastdds::dds::DataReaderQos readerQos(TopicKind kind) const;

  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  const DdsSettings& settings() const { return settings_; }
  const std::string& nodeName() const { return nodeName_; }
  /// This participant's GUID prefix: the sender identity its peers see on every sample.
  eprosima::fastrtps::rtps::GuidPrefix_t guidPrefix() const;

  /// Partition name of a run.
  static std::string partitionOf(const std::string& runId) { return "railcosim." + runId; }

 private:
  eprosima::fastdds::dds::Topic* createTopic(const std::string& name,
                                             eprosima::fastdds::dds::TypeSupport& type);

  DdsSettings settings_;
  std::string nodeName_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::mutex mutex_;
};

}  // namespace railcosim::dds
