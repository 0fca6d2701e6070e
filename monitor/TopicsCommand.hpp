#pragma once

#include "monitor/Command.hpp"

namespace railcosim::monitor {

/// `topics`: every railcosim topic with its type, matched writers, and the samples written per
/// --window (counted by source timestamp, so a late joiner's durable history is not a burst).
class TopicsCommand : public Command {
 public:
  using Command::Command;
  int run(const CommandLimits& limits) override;
};

}  // namespace railcosim::monitor
