#include "common/dds/Participant.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <fastdds/rtps/common/Locator.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "common/dds/DdsError.hpp"
#include "common/dds/SecurityFiles.hpp"

namespace railcosim::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

std::string profileName(Transport t) {
  switch (t) {
    case Transport::SharedMemory:
      return "railcosim_shm";
    case Transport::Udp:
      return "railcosim_udp";
    case Transport::DiscoveryServer:
      return "railcosim_ds";
  }
  return "railcosim_shm";
}

std::string defaultProfilesFile() {
  if (const char* env = std::getenv("RAILCOSIM_PROFILES")) return env;
#ifdef RAILCOSIM_PROFILES_FILE
  return RAILCOSIM_PROFILES_FILE;
#else
  return {};
#endif
}

// Points a Discovery Server client at IP:PORT instead of the profile's address.
void setDiscoveryServer(fdds::DomainParticipantQos& qos, const std::string& address) {
  const auto colon = address.rfind(':');
  if (colon == std::string::npos) {
    throw DdsError("discovery server '" + address + "' must be IP:PORT, e.g. 127.0.0.1:11811");
  }
  const std::string ip = address.substr(0, colon);
  const int port = std::atoi(address.substr(colon + 1).c_str());
  if (port <= 0 || port > 65535) {
    throw DdsError("discovery server '" + address + "': port must be 1..65535");
  }
  auto& servers = qos.wire_protocol().builtin.discovery_config.m_DiscoveryServers;
  if (servers.empty()) throw DdsError("the Discovery Server profile lists no server");
  auto server = servers.front();
  server.metatrafficUnicastLocatorList.clear();
  eprosima::fastrtps::rtps::Locator_t locator;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, ip);
  locator.port = static_cast<uint32_t>(port);
  server.metatrafficUnicastLocatorList.push_back(locator);
  servers.clear();
  servers.push_back(server);
}

}  // namespace

Transport parseTransport(const std::string& text) {
  if (text == "shm") return Transport::SharedMemory;
  if (text == "udp") return Transport::Udp;
  if (text == "ds") return Transport::DiscoveryServer;
  throw DdsError("transport '" + text + "' is not one of: shm, udp, ds");
}

std::string toString(Transport t) {
  switch (t) {
    case Transport::SharedMemory:
      return "shm";
    case Transport::Udp:
      return "udp";
    case Transport::DiscoveryServer:
      return "ds";
  }
  return "shm";
}

Participant::Participant(const DdsSettings& settings, const std::string& nodeName)
    : settings_(settings), nodeName_(nodeName) {
  if (settings_.domainId < 0 || settings_.domainId > 232) {
    throw DdsError("domain id " + std::to_string(settings_.domainId) + " must be in 0..232");
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const std::string file =
      settings_.profilesFile.empty() ? defaultProfilesFile() : settings_.profilesFile;
  if (file.empty() || !std::filesystem::exists(file)) {
    throw DdsError("XML profiles file '" + file +
                   "' not found (set --profiles or RAILCOSIM_PROFILES)");
  }
  if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot load XML profiles from '" + file + "'");
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profileName(settings_.transport), qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError("profile '" + profileName(settings_.transport) + "' missing in " + file);
  }
  qos.name(nodeName_);
  if (!settings_.securityDir.empty()) {
    // DDS-Security (docs/security.md): every file is checked first, for one clear message.
    const SecurityFiles files(settings_.securityDir, settings_.identity);
    files.check();
    for (const auto& [name, value] : files.properties()) {
      qos.properties().properties().emplace_back(name, value);
    }
  }
  if (settings_.transport == Transport::DiscoveryServer) {
    setDiscoveryServer(qos, settings_.discoveryServer);
  }
  participant_ = factory->create_participant(settings_.domainId, qos);
  if (participant_ == nullptr) {
    throw DdsError(settings_.securityDir.empty()
                       ? "cannot create the domain participant"
                       : "cannot create the secure domain participant with identity '" +
                             settings_.identity + "' of " + settings_.securityDir +
                             " (its files passed the checks: see the Fast DDS log above)");
  }

  fdds::PublisherQos pubQos = participant_->get_default_publisher_qos();
  pubQos.partition().push_back(partitionOf(settings_.runId).c_str());
  publisher_ = participant_->create_publisher(pubQos);
  fdds::SubscriberQos subQos = participant_->get_default_subscriber_qos();
  subQos.partition().push_back(partitionOf(settings_.runId).c_str());
  subscriber_ = participant_->create_subscriber(subQos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    factory->delete_participant(participant_);
    throw DdsError("cannot create the publisher/subscriber of partition " +
                   partitionOf(settings_.runId));
  }
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

eprosima::fastrtps::rtps::GuidPrefix_t Participant::guidPrefix() const {
  return participant_->guid().guidPrefix;
}

fdds::Topic* Participant::createTopic(const std::string& name, fdds::TypeSupport& type) {
  if (participant_->find_type(type.get_type_name()).empty()) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw DdsError("cannot register type " + type.get_type_name());
    }
  }
  fdds::Topic* t =
      participant_->create_topic(name, type.get_type_name(), participant_->get_default_topic_qos());
  if (t == nullptr) throw DdsError("cannot create topic " + name);
  topics_[name] = t;
  return t;
}

fdds::DataWriterQos Participant::writerQos(TopicKind kind) const {
  fdds::DataWriterQos q = publisher_->get_default_datawriter_qos();
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.reliability().max_blocking_time = {5, 0};
  // A short heartbeat period keeps a lost sample from stalling a sub-iteration for seconds.
  q.reliable_writer_qos().times.heartbeatPeriod = {0, 20000000};
  // Writer-local settings, no part of QoS matching (any reader matches): a keep-last history is
  // always full, so Fast DDS would piggyback a HEARTBEAT on every sample (and every reader answer
  // it), and a nack-suppression time of 0 wakes the writer's event thread after every send, which
  // then contends for the writer's lock with the next write. Repair of a lost packet waits for the
  // periodic heartbeat instead (one or two periods, 20-40 ms); per step of the paper case the two
  // cost 0.2 ms of a 1.0 ms step (docs/performance.md §3, docs/distributed.md §2).
  q.reliable_writer_qos().disable_heartbeat_piggyback = true;
  q.reliable_writer_qos().times.nackSupressionDuration =
      q.reliable_writer_qos().times.heartbeatPeriod;
  switch (kind) {
    case TopicKind::Case:
    case TopicKind::Durable:
    case TopicKind::Status:
      q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
      q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 1;
      break;
    case TopicKind::Control:
    case TopicKind::Data:
      // Transient-local so that a sample written before discovery has matched the reader (a
      // node's initial state, the first BEGIN_STEP) still reaches it. The protocol is
      // lock-step, so at most a few samples per topic are ever unacknowledged: a history of 16
      // loses none (docs/decisions.md).
      q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
      q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 16;
      break;
  }
  if (kind == TopicKind::Status) {
    q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = {2, 0};
    q.liveliness().announcement_period = {0, 500000000};
    q.resource_limits().max_instances = 1;
  }
  // Data sharing stays off on every transport: with it, Fast DDS 2.9 loses now and then the
  // first sample a late-matching transient-local reader should get from the history (seen in
  // 1 of 20 start-ups here); the shared-memory transport has no such race (docs/decisions.md).
  q.data_sharing().off();
  return q;
}

fdds::DataReaderQos Participant::readerQos(TopicKind kind) const {
  fdds::DataReaderQos q = subscriber_->get_default_datareader_qos();
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  switch (kind) {
    case TopicKind::Case:
    case TopicKind::Durable:
    case TopicKind::Status:
      q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
      q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 1;
      break;
    case TopicKind::Control:
    case TopicKind::Data:
      q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
      q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
      q.resource_limits().max_samples = 256;
      q.resource_limits().allocated_samples = 16;
      break;
  }
  if (kind == TopicKind::Status || kind == TopicKind::Durable) {
    q.resource_limits().max_instances = 256;
    q.resource_limits().max_samples = 256;
    q.resource_limits().max_samples_per_instance = 1;
  }
  if (kind == TopicKind::Status) {
    q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = {2, 0};
  }
  // Data sharing stays off on every transport: with it, Fast DDS 2.9 loses now and then the
  // first sample a late-matching transient-local reader should get from the history (seen in
  // 1 of 20 start-ups here); the shared-memory transport has no such race (docs/decisions.md).
  q.data_sharing().off();
  return q;
}

}  // namespace railcosim::dds
