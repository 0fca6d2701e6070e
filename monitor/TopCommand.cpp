#include "monitor/TopCommand.hpp"

#include <algorithm>
#include <ostream>

#include "monitor/TopFeed.hpp"
#include "monitor/UsageError.hpp"

namespace railcosim::monitor {

TopCommand::TopCommand(MonitorSession& session, const MonitorOptions& options, std::ostream& out,
                       bool terminal)
    : Command(session, options, out),
      terminal_(terminal),
      refresh_(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(options.refresh_s))) {}

int TopCommand::run(const CommandLimits& limits) {
  TopFeed feed(session_.participant());
  TopView view(options_.runId, options_.domain);
  auto nextDraw = Clock::now() + refresh_;
  std::optional<Clock::time_point> firstData;
  long drawn = 0;
  while (!limits.done(drawn)) {
    session_.waitUntil(
        std::min({nextDraw, limits.end(), Clock::now() + std::chrono::milliseconds(100)}),
        limits.stopFlag());
    if (limits.stopped()) break;
    feed.poll(view);
    limits.checkTimeout(view.hasData(), "no coupling report on domain " +
                                            std::to_string(options_.domain) + ", run '" +
                                            options_.runId + "'");
    const auto now = Clock::now();
    if (view.hasData() && !firstData) firstData = now;
    if (options_.once) {
      if (onceDue(view, feed.nodesComplete(), firstData, now)) {
        out_ << view.render(std::chrono::system_clock::now()) << std::flush;
        return 0;
      }
      continue;
    }
    if (now >= nextDraw || now >= limits.end()) {
      redraw(view, drawn);
      ++drawn;
      nextDraw = now + refresh_;
    }
  }
  if (options_.once && !limits.stopped()) snapshotAtEnd(view);
  return 0;
}

bool TopCommand::onceDue(const TopView& view, bool nodesComplete,
                         std::optional<Clock::time_point> firstData, Clock::time_point now) const {
  if (!firstData) return false;
  // A monitor that has just joined may hear the coupler before it has discovered the solver
  // nodes: wait (at most 5 s after the first report) until their rows are there.
  const bool due = now >= *firstData + refresh_ &&
                   (nodesComplete || now >= *firstData + std::chrono::seconds(5));
  return due || view.runEnded();
}

void TopCommand::redraw(const TopView& view, long drawn) {
  if (terminal_) {
    out_ << "\033[H\033[2J";
  } else if (drawn > 0) {
    out_ << "\n";
  }
  out_ << view.render(std::chrono::system_clock::now()) << std::flush;
}

void TopCommand::snapshotAtEnd(const TopView& view) {
  if (!view.hasData()) {
    throw NoDataError("no coupling report within --duration on domain " +
                      std::to_string(options_.domain) + ", run '" + options_.runId + "'");
  }
  out_ << view.render(std::chrono::system_clock::now()) << std::flush;
}

}  // namespace railcosim::monitor
