#pragma once

#include <iosfwd>

#include "monitor/CommandLimits.hpp"
#include "monitor/MonitorOptions.hpp"
#include "monitor/MonitorSession.hpp"

namespace railcosim::monitor {

/// One subcommand of railcosim-monitor (docs/monitor.md): made by main from the session, the
/// validated options and the stream it prints to, then run() once until the limits end it.
/// Problems are thrown (UsageError: exit 2, NoDataError: exit 3); run() returns the exit status.
class Command {
 public:
  Command(MonitorSession& session, const MonitorOptions& options, std::ostream& out)
      : session_(session), options_(options), out_(out) {}
  virtual ~Command() = default;
  Command(const Command&) = delete;
  Command& operator=(const Command&) = delete;

  virtual int run(const CommandLimits& limits) = 0;

 protected:
  MonitorSession& session_;
  const MonitorOptions& options_;
  std::ostream& out_;
};

}  // namespace railcosim::monitor
