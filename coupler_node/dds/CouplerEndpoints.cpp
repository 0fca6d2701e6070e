#include "coupler_node/dds/CouplerEndpoints.hpp"

#include <spdlog/spdlog.h>

#include "common/dds/TopicNames.hpp"

namespace railcosim::coupler::dds {

using railcosim::dds::TopicKind;
namespace topic = railcosim::dds::topic;

CouplerEndpoints::CouplerEndpoints(const core::CouplerSettings& settings,
                                   const CouplerRunOptions& options, const std::atomic<bool>& stop)
    : participant(options.dds, options.nodeName),
      status(participant, options.nodeName, msg::ROLE_COUPLER),
      peers(participant, inbox),
      caseWriter(participant, topic::kCase, TopicKind::Case),
      reportWriter(participant, topic::kCoupling, TopicKind::Durable),
      catalogs(participant, topic::kChannelCatalog, TopicKind::Durable, inbox, {},
               [this](const msg::ChannelCatalog&, const railcosim::dds::TrustedSenders::Guid& w) {
                 return trust.admits(w);
               }),
      channels(participant, topic::kChannels, TopicKind::Data, inbox, {},
               [this](const msg::ChannelSample&, const railcosim::dds::TrustedSenders::Guid& w) {
                 return trust.admits(w);
               }),
      transport(participant, inbox, peers, settings, trust) {
  transport.setStopFlag(&stop);
  transport.setRefusalHandler([this](const railcosim::dds::PeerInfo&, const std::string& message) {
    spdlog::warn("{}", message);
    status.set(status.state(), message);
  });
}

}  // namespace railcosim::coupler::dds
