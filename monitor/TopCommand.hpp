#pragma once

#include <chrono>
#include <optional>

#include "monitor/Command.hpp"
#include "monitor/TopView.hpp"

namespace railcosim::monitor {

/// `top`: a live view of one run, redrawn every --refresh (on a terminal the screen is cleared
/// first; otherwise snapshots follow each other). --once: one snapshot as soon as the view has a
/// coupling report and --refresh more seconds of data (for the rate), then exit.
class TopCommand : public Command {
 public:
  TopCommand(MonitorSession& session, const MonitorOptions& options, std::ostream& out,
             bool terminal);
  int run(const CommandLimits& limits) override;

 private:
  using Clock = MonitorSession::Clock;

  /// --once: the snapshot is due (firstData: when the first coupling report came in).
  bool onceDue(const TopView& view, bool nodesComplete, std::optional<Clock::time_point> firstData,
               Clock::time_point now) const;
  /// One refresh: the screen cleared on a terminal, else a blank line between snapshots.
  void redraw(const TopView& view, long drawn);
  /// --once when --duration ended before the snapshot was due.
  void snapshotAtEnd(const TopView& view);

  bool terminal_;
  Clock::duration refresh_;  ///< --refresh
};

}  // namespace railcosim::monitor
