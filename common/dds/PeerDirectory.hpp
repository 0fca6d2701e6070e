#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "Railcosim.h"
#include "common/dds/Inbox.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"

namespace railcosim::dds {

/// A node as a peer binds it: its name and the participant that publishes its status (two
/// processes may claim one name; only the participant tells them apart).
struct PeerId {
  std::string node;
  eprosima::fastrtps::rtps::GuidPrefix_t participant;
};

/// What a node last said about itself on railcosim/status.
struct PeerInfo {
  std::string node;
  eprosima::fastrtps::rtps::GuidPrefix_t participant;  ///< of the status writer
  msg::NodeRole role = msg::ROLE_MONITOR;
  msg::NodeState state = msg::STATE_STARTING;
  std::string message;
  std::uint64_t heartbeat = 0;
  std::string host;
  long pid = 0;
  std::uint32_t step = 0;
  std::uint32_t iteration = 0;
  double time_s = 0.0;
  double wall_time_s = 0.0;
  std::chrono::steady_clock::time_point lastSeen;
  std::uint64_t firstHeard = 0;  ///< order in which the directory first heard of the peer
  PeerId id() const { return PeerId{node, participant}; }
};

/// The nodes of a run as seen through their status heartbeats, one entry per (name,
/// participant). poll() from the main thread.
class PeerDirectory {
 public:
  PeerDirectory(Participant& participant, Inbox& inbox);

  /// Moves new status samples into the directory; returns true if anything changed.
  bool poll();
  std::vector<PeerInfo> peers() const;
  std::optional<PeerInfo> find(const PeerId& id) const;
  /// The node whose status the participant publishes (the first heard of, if several).
  std::optional<PeerInfo> ofParticipant(const eprosima::fastrtps::rtps::GuidPrefix_t& p) const;
  /// Nodes of a role, in name order (monitors never count).
  std::vector<PeerInfo> byRole(msg::NodeRole role) const;
  /// Peers among `nodes` that are still expected to run but have not been heard from within
  /// timeout (a finished or aborted node is not lost).
  std::vector<PeerInfo> lost(const std::vector<PeerId>& nodes,
                             std::chrono::milliseconds timeout) const;

 private:
  static std::string keyOf(const std::string& node,
                           const eprosima::fastrtps::rtps::GuidPrefix_t& participant);

  Reader<msg::NodeStatus> reader_;
  std::map<std::string, PeerInfo> peers_;
  std::uint64_t heard_ = 0;
};

/// Text of a role or state for messages ("fluid", "READY").
std::string toString(msg::NodeRole role);
std::string toString(msg::NodeState state);

}  // namespace railcosim::dds
