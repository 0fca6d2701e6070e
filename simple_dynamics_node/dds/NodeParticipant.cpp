#include "dds/NodeParticipant.hpp"

#include <cstdlib>
#include <memory>
#include <stdexcept>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

namespace simple_dynamics::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

void useUdpOnly(fdds::DomainParticipantQos& qos) {
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->sendBufferSize = 1 << 20;
  udp->receiveBufferSize = 1 << 20;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(udp);
}

// Client of Discovery Server 0 at IP:PORT.
void useDiscoveryServer(fdds::DomainParticipantQos& qos, const std::string& address) {
  const auto colon = address.rfind(':');
  const int port = colon == std::string::npos ? 0 : std::atoi(address.c_str() + colon + 1);
  if (colon == std::string::npos || port <= 0 || port > 65535) {
    throw std::invalid_argument("--discovery-server '" + address + "': expected IP:PORT");
  }
  rtps::Locator_t locator;
  if (!rtps::IPLocator::setIPv4(locator, address.substr(0, colon))) {
    throw std::invalid_argument("--discovery-server '" + address + "': not an IPv4 address");
  }
  locator.port = static_cast<uint32_t>(port);
  rtps::RemoteServerAttributes server;
  server.ReadguidPrefix("44.53.00.5f.45.50.52.4f.53.49.4d.41");
  server.metatrafficUnicastLocatorList.push_back(locator);
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  discovery.m_DiscoveryServers.clear();
  discovery.m_DiscoveryServers.push_back(server);
  discovery.discoveryServer_client_syncperiod = eprosima::fastrtps::Duration_t(0, 250000000);
}

}  // namespace

NodeParticipant::NodeParticipant(const ParticipantOptions& options) : options_(options) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  if (!options_.profilesFile.empty()) {
    if (factory->load_XML_profiles_file(options_.profilesFile) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("--profiles '" + options_.profilesFile + "' cannot be loaded");
    }
    const std::string profile = "railcosim_" + options_.transport;
    if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("profile '" + profile + "' missing in " + options_.profilesFile);
    }
    if (options_.transport == "ds") {
      // Keep the profile's server prefix, point it at the requested address.
      auto& servers = qos.wire_protocol().builtin.discovery_config.m_DiscoveryServers;
      fdds::DomainParticipantQos probe;
      useDiscoveryServer(probe, options_.discoveryServer);
      if (!servers.empty()) {
        servers.front().metatrafficUnicastLocatorList =
            probe.wire_protocol()
                .builtin.discovery_config.m_DiscoveryServers.front()
                .metatrafficUnicastLocatorList;
      }
    }
  } else {
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.leaseDuration = eprosima::fastrtps::Duration_t(3, 0);
    discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(1, 0);
    if (options_.transport == "udp" || options_.transport == "ds") useUdpOnly(qos);
    if (options_.transport == "ds") useDiscoveryServer(qos, options_.discoveryServer);
  }
  qos.name(options_.nodeName);
  if (!options_.securityDir.empty()) {
    // The Fast DDS built-in security plugins (docs/security.md §3), files as §4 lays them out.
    const std::string dir = "file://" + options_.securityDir + "/";
    const std::string id = dir + options_.identity + "/";
    auto& props = qos.properties().properties();
    props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", dir + "ca.pem");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", id + "cert.pem");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", id + "key.pem");
    props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", dir + "ca.pem");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance",
                       dir + "governance.smime");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                       id + "permissions.smime");
    props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  }
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(options_.domain), qos);
  if (participant_ == nullptr) throw std::runtime_error("cannot create the DDS participant");
  const std::string partition = "railcosim." + options_.runId;
  fdds::PublisherQos pq = participant_->get_default_publisher_qos();
  pq.partition().push_back(partition.c_str());
  publisher_ = participant_->create_publisher(pq);
  fdds::SubscriberQos sq = participant_->get_default_subscriber_qos();
  sq.partition().push_back(partition.c_str());
  subscriber_ = participant_->create_subscriber(sq);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("cannot create the publisher/subscriber of partition " + partition);
  }
}

NodeParticipant::~NodeParticipant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* NodeParticipant::topic(const std::string& name, fdds::TypeSupport type) {
  auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  if (participant_->find_type(type.get_type_name()).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register type " + type.get_type_name());
  }
  fdds::Topic* t =
      participant_->create_topic(name, type.get_type_name(), participant_->get_default_topic_qos());
  if (t == nullptr) throw std::runtime_error("cannot create topic " + name);
  topics_[name] = t;
  return t;
}

fdds::DataWriterQos NodeParticipant::writerQos(TopicQos kind) const {
  fdds::DataWriterQos q = publisher_->get_default_datawriter_qos();
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.reliability().max_blocking_time = {5, 0};
  q.reliable_writer_qos().times.heartbeatPeriod = {0, 20000000};  // 20 ms: fast repair under loss
  // Writer-local, not matched against readers: no heartbeat on every sample of the always-full
  // keep-last history, no event-thread wake-up after every send (docs/writing-a-node.md §QoS).
  q.reliable_writer_qos().disable_heartbeat_piggyback = true;
  q.reliable_writer_qos().times.nackSupressionDuration =
      q.reliable_writer_qos().times.heartbeatPeriod;
  q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = kind == TopicQos::Stream ? 16 : 1;
  if (kind == TopicQos::Status) {
    q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = {2, 0};
    q.liveliness().announcement_period = {0, 500000000};
  }
  q.data_sharing().off();
  return q;
}

fdds::DataReaderQos NodeParticipant::readerQos(TopicQos kind) const {
  fdds::DataReaderQos q = subscriber_->get_default_datareader_qos();
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  if (kind == TopicQos::Stream) {
    q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  } else {
    q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = 1;
  }
  if (kind == TopicQos::Status) {
    q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = {2, 0};
  }
  q.data_sharing().off();
  return q;
}

}  // namespace simple_dynamics::dds
