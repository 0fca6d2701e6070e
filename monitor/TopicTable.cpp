#include "monitor/TopicTable.hpp"

#include "Railcosim.h"
#include "common/dds/TopicNames.hpp"
#include "monitor/ChannelTap.hpp"
#include "monitor/TypedTap.hpp"
#include "monitor/UsageError.hpp"

namespace railcosim::monitor {

namespace topic = dds::topic;
using dds::TopicKind;

const std::vector<TopicSpec>& TopicTable::all() {
  static const std::vector<TopicSpec> topics = {
      {topic::kCase, "CaseDescription", TopicKind::Case},
      {topic::kControl, "StepControl", TopicKind::Control},
      {topic::kKinematicsSolved, "BodyKinematics", TopicKind::Data},
      {topic::kKinematicsApplied, "BodyKinematics", TopicKind::Data},
      {topic::kLoadsComputed, "AeroLoads", TopicKind::Data},
      {topic::kLoadsApplied, "AeroLoads", TopicKind::Data},
      {topic::kStatus, "NodeStatus", TopicKind::Status},
      {topic::kCoupling, "CouplingReport", TopicKind::Durable},
      {topic::kChannels, "ChannelSample", TopicKind::Data},
      {topic::kChannelCatalog, "ChannelCatalog", TopicKind::Durable},
  };
  return topics;
}

const TopicSpec& TopicTable::find(const std::string& name) {
  for (const auto& t : all()) {
    if (t.name == name || t.name == "railcosim/" + name) return t;
  }
  std::string list;
  for (const auto& t : all()) list += (list.empty() ? "" : ", ") + t.name;
  throw UsageError("unknown topic '" + name + "'; the railcosim topics are: " + list);
}

std::unique_ptr<TopicTap> TopicTable::open(dds::Participant& participant, const TopicSpec& spec,
                                           Delivery delivery) {
  const std::string& n = spec.name;
  const bool volatileKind = spec.kind == TopicKind::Control || spec.kind == TopicKind::Data;
  const Delivery d = volatileKind ? delivery : Delivery::Reliable;
  if (n == topic::kCase) {
    return std::make_unique<TypedTap<msg::CaseDescription>>(participant, n, spec.kind, d);
  }
  if (n == topic::kControl) {
    return std::make_unique<TypedTap<msg::StepControl>>(participant, n, spec.kind, d);
  }
  if (n == topic::kKinematicsSolved || n == topic::kKinematicsApplied) {
    return std::make_unique<TypedTap<msg::BodyKinematics>>(participant, n, spec.kind, d);
  }
  if (n == topic::kLoadsComputed || n == topic::kLoadsApplied) {
    return std::make_unique<TypedTap<msg::AeroLoads>>(participant, n, spec.kind, d);
  }
  if (n == topic::kStatus) {
    return std::make_unique<TypedTap<msg::NodeStatus>>(participant, n, spec.kind, d);
  }
  if (n == topic::kCoupling) {
    return std::make_unique<TypedTap<msg::CouplingReport>>(participant, n, spec.kind, d);
  }
  if (n == topic::kChannels) return std::make_unique<ChannelTap>(participant, d);
  if (n == topic::kChannelCatalog) {
    return std::make_unique<TypedTap<msg::ChannelCatalog>>(participant, n, spec.kind, d);
  }
  throw UsageError("no reader for topic '" + n + "'");
}

}  // namespace railcosim::monitor
