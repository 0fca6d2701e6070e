#include "monitor/ChannelTap.hpp"

#include "common/dds/TopicNames.hpp"
#include "monitor/MessageFields.hpp"

namespace railcosim::monitor {

ChannelTap::ChannelTap(dds::Participant& participant, Delivery delivery)
    : samples_(participant, dds::topic::kChannels, dds::TopicKind::Data, delivery),
      catalogs_(participant, dds::topic::kChannelCatalog, dds::TopicKind::Durable) {}

std::vector<TapSample> ChannelTap::take(bool decode) {
  for (const auto& c : catalogs_.takeAll()) {
    std::vector<std::string> names;
    for (const auto& ch : c.sample.channels()) names.push_back(ch.name().to_string());
    names_[c.sample.node().to_string()] = std::move(names);
  }
  for (auto& t : samples_.takeAll()) pending_.push_back(std::move(t));
  constexpr auto kCatalogWait = std::chrono::seconds(1);
  const auto now = std::chrono::system_clock::now();
  std::vector<TapSample> out;
  std::vector<Timed<msg::ChannelSample>> still;
  for (auto& t : pending_) {
    const bool known = names_.count(t.sample.node().to_string()) != 0;
    if (decode && !known && now - t.received < kCatalogWait) {
      still.push_back(std::move(t));
      continue;
    }
    TapSample s;
    s.runId = t.sample.header().run_id().to_string();
    s.step = t.sample.header().step();
    s.iteration = t.sample.header().iteration();
    s.time_s = t.sample.header().time_s();
    s.source = t.sample.node().to_string();
    s.written = t.written;
    s.received = t.received;
    if (decode) {
      const auto it = names_.find(t.sample.node().to_string());
      s.fields = toFields(t.sample, it == names_.end() ? nullptr : &it->second);
    }
    out.push_back(std::move(s));
  }
  pending_ = std::move(still);
  return out;
}

}  // namespace railcosim::monitor
