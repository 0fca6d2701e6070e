#include "monitor/HzCommand.hpp"

#include <cstdio>
#include <optional>
#include <ostream>

#include "monitor/IntervalStats.hpp"
#include "monitor/TopicTable.hpp"

namespace railcosim::monitor {
namespace {

double secondsOf(SystemTime t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

}  // namespace

int HzCommand::run(const CommandLimits& limits) {
  using Clock = MonitorSession::Clock;
  const TopicSpec& spec = TopicTable::find(options_.topic);
  auto tap = TopicTable::open(session_.participant(), spec, Delivery::BestEffort);
  const auto window = std::chrono::duration_cast<SystemTime::duration>(
      std::chrono::duration<double>(options_.window_s));
  const auto grace = std::chrono::milliseconds(50);
  std::vector<SystemTime> pending;
  std::optional<SystemTime> previous;  // last sample before the current window
  bool started = false;
  SystemTime windowStart;
  std::size_t total = 0;
  long reports = 0;
  while (!limits.done(reports)) {
    session_.waitUntil(std::min(limits.end(), Clock::now() + std::chrono::milliseconds(100)),
                       limits.stopFlag());
    if (limits.stopped()) break;
    for (const auto& s : tap->take(false)) {
      if (!started && s.source != session_.nodeName()) {
        started = true;
        windowStart = s.received;
      }
      pending.push_back(s.written);
      ++total;
    }
    limits.checkTimeout(started, "no sample on " + spec.name + " (domain " +
                                     std::to_string(options_.domain) + ", run '" + options_.runId +
                                     "')");
    const auto now = std::chrono::system_clock::now();
    const bool last = Clock::now() >= limits.end();
    if (!started || (now < windowStart + window + grace && !last)) continue;
    const SystemTime windowEnd = last ? std::min(now, windowStart + window) : windowStart + window;
    std::vector<double> times;
    std::vector<SystemTime> keep;
    std::optional<SystemTime> newest;
    for (const auto& w : pending) {
      if (w < windowEnd) {
        // History written before the window still anchors its first interval.
        if (w < windowStart) {
          if (!previous || w > *previous) previous = w;
        } else {
          times.push_back(secondsOf(w));
          if (!newest || w > *newest) newest = w;
        }
      } else {
        keep.push_back(w);
      }
    }
    if (previous && !times.empty()) times.push_back(secondsOf(*previous));
    pending = std::move(keep);
    const IntervalStats st = IntervalStats::of(times);
    char line[256];
    const double length_s = std::chrono::duration<double>(windowEnd - windowStart).count();
    if (st.intervals == 0) {
      std::snprintf(line, sizeof(line), "%s: no new samples in the last %.1f s (%zu received)\n",
                    spec.name.c_str(), length_s, total);
    } else {
      std::snprintf(line, sizeof(line),
                    "%s: rate %.2f Hz  min %.6f s  max %.6f s  std dev %.6f s  window %zu\n",
                    spec.name.c_str(), st.rate_hz, st.min_s, st.max_s, st.std_s, st.intervals);
    }
    out_ << line << std::flush;
    if (newest) previous = newest;
    ++reports;
    windowStart = windowEnd;
    if (last) break;
  }
  return 0;
}

}  // namespace railcosim::monitor
