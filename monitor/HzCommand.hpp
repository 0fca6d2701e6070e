#pragma once

#include "monitor/Command.hpp"

namespace railcosim::monitor {

/// `hz TOPIC`: per --window, the rate of a topic and the min/max/std of the intervals between
/// the source timestamps of its samples.
class HzCommand : public Command {
 public:
  using Command::Command;
  int run(const CommandLimits& limits) override;
};

}  // namespace railcosim::monitor
