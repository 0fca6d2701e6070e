#pragma once

#include "monitor/Command.hpp"

namespace railcosim::monitor {

/// `echo TOPIC [--field F]...`: decoded samples as YAML documents (`---` after each), or with
/// --field one line per sample, `F: value` for each field.
class EchoCommand : public Command {
 public:
  using Command::Command;
  int run(const CommandLimits& limits) override;
};

}  // namespace railcosim::monitor
