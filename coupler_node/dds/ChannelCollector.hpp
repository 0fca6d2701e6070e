#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "Railcosim.h"
#include "common/dds/Inbox.hpp"
#include "common/dds/Reader.hpp"
#include "coupler_node/core/ChannelColumn.hpp"
#include "coupler_node/core/CouplerSettings.hpp"
#include "coupler_node/dds/DdsCouplingTransport.hpp"

namespace railcosim::coupler::dds {

/// The nodes' extra output channels (docs/protocol.md §2): merges their channel catalogs into
/// the channel columns of timeseries.csv, then collects each step's channel samples from every
/// node that declared some, in catalog order. Call sequence: merge() once the nodes are bound,
/// then collect() per step.
class ChannelCollector {
 public:
  ChannelCollector(railcosim::dds::Reader<msg::ChannelSample>& channels,
                   railcosim::dds::Inbox& inbox, DdsCouplingTransport& transport,
                   const core::CouplerSettings& settings);

  /// Waits (10 s at most) for every node's catalog and returns the channel columns. A channel
  /// named like another node's channel or like one of the coupler's own columns is prefixed
  /// with its node's name; a node without a catalog is logged and gives no channels.
  std::vector<core::ChannelColumn> merge(railcosim::dds::Reader<msg::ChannelCatalog>& catalogs,
                                         const RunNodes& nodes);
  /// How many nodes published a catalog (after merge()).
  std::size_t catalogsFound() const { return catalogsFound_; }
  /// The channel values of one step and iteration. Throws CouplingError if a node sends none
  /// within run.timeouts.sample_s (or within wait_s, when given: the failure path's short wait),
  /// or another number of values than its catalog declares.
  std::vector<double> collect(std::uint32_t step, std::uint32_t iteration,
                              std::optional<double> wait_s = std::nullopt);

 private:
  railcosim::dds::Reader<msg::ChannelSample>& channels_;
  railcosim::dds::Inbox& inbox_;
  DdsCouplingTransport& transport_;
  const core::CouplerSettings& settings_;
  std::vector<std::string> channelNodes_;            ///< nodes with channels, catalog order
  std::map<std::string, std::size_t> channelCount_;  ///< values per sample, by node
  std::size_t catalogsFound_ = 0;
};

}  // namespace railcosim::coupler::dds
