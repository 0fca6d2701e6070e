#pragma once

#include <atomic>

#include "Railcosim.h"
#include "coupler_node/core/CouplerSettings.hpp"
#include "coupler_node/dds/CouplerRunOptions.hpp"
#include "coupler_node/dds/DdsCouplingTransport.hpp"
#include "dds/Inbox.hpp"
#include "dds/Participant.hpp"
#include "dds/PeerDirectory.hpp"
#include "dds/Reader.hpp"
#include "dds/StatusPublisher.hpp"
#include "dds/TrustedSenders.hpp"
#include "dds/Writer.hpp"

namespace railcosim::coupler {

/// The DDS entities of one coupler run (docs/protocol.md §2), created in this order and
/// released in the reverse one. Once the nodes are bound, the channel readers and the transport
/// read only the samples of their participants (`trust`, docs/security.md §2); a node claiming
/// a role that is taken is refused at any time, named in the log and in the coupler's status.
struct CouplerEndpoints {
  CouplerEndpoints(const CouplerSettings& settings, const CouplerRunOptions& options,
                   const std::atomic<bool>& stop);

  dds::Participant participant;
  dds::Inbox inbox;
  dds::StatusPublisher status;
  dds::PeerDirectory peers;
  dds::Writer<msg::CaseDescription> caseWriter;
  dds::Writer<msg::CouplingReport> reportWriter;
  dds::TrustedSenders trust;
  dds::Reader<msg::ChannelCatalog> catalogs;
  dds::Reader<msg::ChannelSample> channels;
  DdsCouplingTransport transport;
};

}  // namespace railcosim::coupler
