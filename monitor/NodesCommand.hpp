#pragma once

#include "monitor/Command.hpp"

namespace railcosim::monitor {

/// `nodes`: the table of nodes heard on railcosim/status, once per --window.
class NodesCommand : public Command {
 public:
  using Command::Command;
  int run(const CommandLimits& limits) override;
};

}  // namespace railcosim::monitor
