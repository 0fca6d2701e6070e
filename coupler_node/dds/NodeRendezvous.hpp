#pragma once

#include <atomic>
#include <map>
#include <vector>

#include "Railcosim.h"
#include "common/dds/DdsSettings.hpp"
#include "common/dds/Inbox.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/PeerDirectory.hpp"
#include "coupler_node/core/CouplerSettings.hpp"
#include "coupler_node/dds/DdsCouplingTransport.hpp"

namespace railcosim::coupler::dds {

/// The start-up wait of docs/protocol.md §3: polls the nodes' status until a dynamics node and,
/// if the mode needs one, a fluid node are READY, within run.timeouts.startup_s. Per role the
/// READY node heard of first is chosen; the others are refused once the nodes are bound. Throws
/// CouplingError (interrupted, another coupler in the run, timed out naming the nodes seen) or
/// CaseRejected (a node failed to start).
class NodeRendezvous {
 public:
  NodeRendezvous(const railcosim::dds::Participant& participant,
                 railcosim::dds::PeerDirectory& peers, railcosim::dds::Inbox& inbox,
                 const core::CouplerSettings& settings, const railcosim::dds::DdsSettings& dds);
  RunNodes wait(const std::atomic<bool>& stop);

 private:
  using ReadyNodes = std::map<msg::NodeRole, std::vector<railcosim::dds::PeerInfo>>;
  /// The READY nodes of the run's roles; throws on another coupler or a node that failed.
  ReadyNodes readyNodes() const;
  /// The timeout error, naming every node seen and its state.
  std::string timeoutMessage(bool fluidOk) const;

  const railcosim::dds::Participant& participant_;
  railcosim::dds::PeerDirectory& peers_;
  railcosim::dds::Inbox& inbox_;
  const core::CouplerSettings& settings_;
  const railcosim::dds::DdsSettings& dds_;
};

}  // namespace railcosim::coupler::dds
