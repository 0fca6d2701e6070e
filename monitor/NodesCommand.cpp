#include "monitor/NodesCommand.hpp"

#include <ostream>

#include "monitor/DiscoverySettle.hpp"
#include "monitor/NodeTable.hpp"

namespace railcosim::monitor {

int NodesCommand::run(const CommandLimits& limits) {
  using Clock = MonitorSession::Clock;
  NodeTable table(session_.participant());
  const auto window =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.window_s));
  const bool showRun = options_.runId.find_first_of("*?") != std::string::npos;
  auto windowEnd = Clock::now() + window;
  const auto firstWindowEnd = windowEnd;
  // The first table waits, past its window, until no row has come in for 0.5 s (at most 2 s
  // more): a monitor that has just joined discovers the run's participants one after another,
  // and on a loaded machine the last can come after the first window (docs/monitor.md).
  const auto quiet = std::chrono::milliseconds(500);
  const auto maxExtra = std::chrono::seconds(2);
  DiscoverySettle<std::size_t> discovery(0, quiet);
  long reports = 0;
  while (!limits.done(reports)) {
    const auto wake = reports == 0
                          ? std::min(windowEnd, Clock::now() + std::chrono::milliseconds(100))
                          : windowEnd;
    session_.waitUntil(std::min(wake, limits.end()), limits.stopFlag());
    table.poll();
    if (limits.stopped()) break;
    discovery.observe(table.rows().size(), Clock::now());
    bool others = false;
    for (const auto& r : table.rows()) others = others || r.node != session_.nodeName();
    limits.checkTimeout(others, "no node status on domain " + std::to_string(options_.domain) +
                                    ", run '" + options_.runId +
                                    "' (is a run going, with the same --domain and "
                                    "--transport?)");
    const auto now = Clock::now();
    if (now >= windowEnd || now >= limits.end()) {
      const bool settling =
          reports == 0 && !discovery.settled(now, firstWindowEnd + maxExtra) && now < limits.end();
      if (settling) continue;
      if (others) {
        if (reports > 0) out_ << "\n";
        out_ << NodeTable::render(table.rows(), std::chrono::system_clock::now(), showRun)
             << std::flush;
        ++reports;
      }
      windowEnd = reports == 1 ? now + window : windowEnd + window;
    }
  }
  return 0;
}

}  // namespace railcosim::monitor
