#pragma once

#include <atomic>

#include "Railcosim.h"
#include "common/dds/Inbox.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/PeerDirectory.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/StatusPublisher.hpp"
#include "common/dds/TrustedSenders.hpp"
#include "common/dds/Writer.hpp"
#include "coupler_node/core/CouplerSettings.hpp"
#include "coupler_node/dds/CouplerRunOptions.hpp"
#include "coupler_node/dds/DdsCouplingTransport.hpp"

namespace railcosim::coupler::dds {

/// The DDS entities of one coupler run (docs/protocol.md §2), created in this order and
/// released in the reverse one. Once the nodes are bound, the channel readers and the transport
/// read only the samples of their participants (`trust`, docs/security.md §2); a node claiming
/// a role that is taken is refused at any time, named in the log and in the coupler's status.
struct CouplerEndpoints {
  CouplerEndpoints(const core::CouplerSettings& settings, const CouplerRunOptions& options,
                   const std::atomic<bool>& stop);

  railcosim::dds::Participant participant;
  railcosim::dds::Inbox inbox;
  railcosim::dds::StatusPublisher status;
  railcosim::dds::PeerDirectory peers;
  railcosim::dds::Writer<msg::CaseDescription> caseWriter;
  railcosim::dds::Writer<msg::CouplingReport> reportWriter;
  railcosim::dds::TrustedSenders trust;
  railcosim::dds::Reader<msg::ChannelCatalog> catalogs;
  railcosim::dds::Reader<msg::ChannelSample> channels;
  DdsCouplingTransport transport;
};

}  // namespace railcosim::coupler::dds
