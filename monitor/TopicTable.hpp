#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/dds/Participant.hpp"
#include "common/dds/TopicKind.hpp"
#include "monitor/TopicTap.hpp"

namespace railcosim::monitor {

/// One railcosim topic as the monitor knows it (design.md section 2).
struct TopicSpec {
  std::string name;  ///< "railcosim/coupling"
  std::string type;  ///< IDL type, "CouplingReport"
  dds::TopicKind kind;
};

/// The railcosim topics, their types and QoS families; opens a TopicTap on any of them.
class TopicTable {
 public:
  /// Every topic, in the order of design.md section 2.
  static const std::vector<TopicSpec>& all();
  /// By full name or without the "railcosim/" prefix ("coupling", "kinematics/solved");
  /// throws UsageError listing the topics otherwise.
  static const TopicSpec& find(const std::string& name);
  /// delivery applies to the control and data topics; the durable ones are always read
  /// reliably, with their history.
  static std::unique_ptr<TopicTap> open(dds::Participant& participant, const TopicSpec& spec,
                                        Delivery delivery);
};

}  // namespace railcosim::monitor
