#include "common/dds/PeerDirectory.hpp"

#include "common/dds/TopicNames.hpp"
#include "common/dds/TrustedSenders.hpp"

namespace railcosim::dds {

PeerDirectory::PeerDirectory(Participant& participant, Inbox& inbox)
    : reader_(participant, topic::kStatus, TopicKind::Status, inbox) {}

bool PeerDirectory::poll() {
  bool changed = false;
  for (const auto& r : reader_.takeAllReceived()) {
    const auto& s = r.sample;
    PeerInfo& p = peers_[keyOf(s.node().to_string(), r.sender.guidPrefix)];
    changed = changed || p.state != s.state() || p.node.empty();
    if (p.node.empty()) p.firstHeard = ++heard_;
    p.node = s.node().to_string();
    p.participant = r.sender.guidPrefix;
    p.role = s.role();
    p.state = s.state();
    p.message = s.message().to_string();
    p.heartbeat = s.heartbeat();
    p.host = s.host().to_string();
    p.pid = s.pid();
    p.step = s.header().step();
    p.iteration = s.header().iteration();
    p.time_s = s.header().time_s();
    p.wall_time_s = s.wall_time_s();
    p.lastSeen = std::chrono::steady_clock::now();
  }
  return changed;
}

std::vector<PeerInfo> PeerDirectory::peers() const {
  std::vector<PeerInfo> out;
  for (const auto& [name, p] : peers_) out.push_back(p);
  return out;
}

std::string PeerDirectory::keyOf(const std::string& node,
                                 const eprosima::fastrtps::rtps::GuidPrefix_t& participant) {
  return node + "@" + participantText(participant);
}

std::optional<PeerInfo> PeerDirectory::find(const PeerId& id) const {
  const auto it = peers_.find(keyOf(id.node, id.participant));
  if (it == peers_.end()) return std::nullopt;
  return it->second;
}

std::optional<PeerInfo> PeerDirectory::ofParticipant(
    const eprosima::fastrtps::rtps::GuidPrefix_t& participant) const {
  std::optional<PeerInfo> out;
  for (const auto& [key, p] : peers_) {
    if (p.participant == participant && (!out || p.firstHeard < out->firstHeard)) out = p;
  }
  return out;
}

std::vector<PeerInfo> PeerDirectory::byRole(msg::NodeRole role) const {
  std::vector<PeerInfo> out;
  for (const auto& [name, p] : peers_) {
    if (p.role == role) out.push_back(p);
  }
  return out;
}

std::vector<PeerInfo> PeerDirectory::lost(const std::vector<PeerId>& nodes,
                                          std::chrono::milliseconds timeout) const {
  std::vector<PeerInfo> out;
  const auto now = std::chrono::steady_clock::now();
  for (const auto& n : nodes) {
    const auto it = peers_.find(keyOf(n.node, n.participant));
    if (it == peers_.end()) continue;
    const PeerInfo& p = it->second;
    const bool ended = p.state == msg::STATE_FINISHED || p.state == msg::STATE_ABORTED;
    if (!ended && now - p.lastSeen > timeout) out.push_back(p);
  }
  return out;
}

std::string toString(msg::NodeRole role) {
  switch (role) {
    case msg::ROLE_COUPLER:
      return "coupler";
    case msg::ROLE_FLUID:
      return "fluid";
    case msg::ROLE_DYNAMICS:
      return "dynamics";
    case msg::ROLE_MONITOR:
      return "monitor";
  }
  return "unknown";
}

std::string toString(msg::NodeState state) {
  switch (state) {
    case msg::STATE_STARTING:
      return "STARTING";
    case msg::STATE_WAITING:
      return "WAITING";
    case msg::STATE_CONFIGURING:
      return "CONFIGURING";
    case msg::STATE_READY:
      return "READY";
    case msg::STATE_RUNNING:
      return "RUNNING";
    case msg::STATE_FINISHED:
      return "FINISHED";
    case msg::STATE_ABORTED:
      return "ABORTED";
    case msg::STATE_ERROR:
      return "ERROR";
  }
  return "UNKNOWN";
}

}  // namespace railcosim::dds
