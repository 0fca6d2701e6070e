#include "coupler_node/dds/ChannelCollector.hpp"

#include <chrono>
#include <optional>

#include <spdlog/spdlog.h>

#include "coupler_node/core/CouplingError.hpp"
#include "coupler_node/output/ResultsWriter.hpp"

namespace railcosim::coupler::dds {

using Clock = std::chrono::steady_clock;

ChannelCollector::ChannelCollector(railcosim::dds::Reader<msg::ChannelSample>& channels,
                                   railcosim::dds::Inbox& inbox, DdsCouplingTransport& transport,
                                   const core::CouplerSettings& settings)
    : channels_(channels), inbox_(inbox), transport_(transport), settings_(settings) {}

std::vector<core::ChannelColumn> ChannelCollector::merge(
    railcosim::dds::Reader<msg::ChannelCatalog>& catalogs, const RunNodes& nodes) {
  const auto catalogDeadline = Clock::now() + std::chrono::seconds(10);
  std::map<std::string, msg::ChannelCatalog> found;
  while (found.size() < nodes.all().size() && Clock::now() < catalogDeadline) {
    for (auto& cat : catalogs.takeAll()) found[cat.node().to_string()] = cat;
    inbox_.waitUntil(Clock::now() + std::chrono::milliseconds(50),
                     [&] { return catalogs.queued() > 0; });
    transport_.checkNodes();
  }
  catalogsFound_ = found.size();
  // The fluid reports its loads as <car>_fz_n too: such a name clashes with a coupler column.
  std::map<std::string, int> uses;
  for (const auto& col : output::ResultsWriter::stateColumns(settings_.bodies)) uses[col] = 1;
  for (const auto& n : nodes.all()) {
    if (!found.count(n)) continue;
    for (const auto& ci : found[n].channels()) ++uses[ci.name().to_string()];
  }
  std::vector<core::ChannelColumn> columns;
  for (const auto& n : nodes.all()) {
    if (!found.count(n)) {
      spdlog::warn("node '{}' published no channel catalog: no channels from it", n);
      continue;
    }
    const auto& list = found[n].channels();
    if (list.empty()) continue;
    channelNodes_.push_back(n);
    channelCount_[n] = list.size();
    for (const auto& ci : list) {
      std::string name = ci.name().to_string();
      if (uses[name] > 1) name = n + "." + name;
      columns.push_back(core::ChannelColumn{name, ci.unit().to_string(), n});
    }
  }
  return columns;
}

std::vector<double> ChannelCollector::collect(std::uint32_t step, std::uint32_t iteration,
                                              std::optional<double> wait_s) {
  std::vector<double> values;
  for (const auto& n : channelNodes_) {
    const auto match = [&](const msg::ChannelSample& s) {
      return s.node().to_string() == n && s.header().step() == step &&
             s.header().iteration() == iteration;
    };
    const auto until = Clock::now() + std::chrono::milliseconds(static_cast<long>(
                                          wait_s.value_or(settings_.timeouts.sample_s) * 1e3));
    std::optional<msg::ChannelSample> s;
    while (!(s = channels_.takeFirst(match))) {
      if (Clock::now() > until) {
        throw core::CouplingError("no channels from node '" + n + "' for step " +
                                  std::to_string(step) +
                                  (wait_s ? " within " + std::to_string(*wait_s) + " s"
                                          : std::string(" within run.timeouts.sample_s")));
      }
      inbox_.waitUntil(Clock::now() + std::chrono::milliseconds(100),
                       [&] { return channels_.any(match); });
      transport_.checkNodes();
    }
    if (s->values().size() != channelCount_[n]) {
      throw core::CouplingError("node '" + n + "' sent " + std::to_string(s->values().size()) +
                                " channel values for step " + std::to_string(step) +
                                ", its catalog declares " + std::to_string(channelCount_[n]));
    }
    values.insert(values.end(), s->values().begin(), s->values().end());
  }
  return values;
}

}  // namespace railcosim::coupler::dds
