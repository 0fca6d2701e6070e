#include "monitor/TopicsCommand.hpp"

#include <cstdio>
#include <memory>
#include <optional>
#include <ostream>
#include <vector>

#include "monitor/DiscoverySettle.hpp"
#include "monitor/TopicTable.hpp"

namespace railcosim::monitor {
namespace {

std::string kindText(dds::TopicKind k) {
  switch (k) {
    case dds::TopicKind::Case:
      return "case";
    case dds::TopicKind::Control:
      return "control";
    case dds::TopicKind::Data:
      return "data";
    case dds::TopicKind::Status:
      return "status";
    case dds::TopicKind::Durable:
      return "durable";
  }
  return "?";
}

struct TopicCounter {
  const TopicSpec* spec = nullptr;
  std::unique_ptr<TopicTap> tap;
  std::vector<SystemTime> pending;  ///< source times not yet counted in a window
  std::size_t total = 0;
  long lastStep = -1;
};

/// A counter per railcosim topic, each with its own reader.
std::vector<TopicCounter> openCounters(MonitorSession& session) {
  std::vector<TopicCounter> topics;
  for (const auto& spec : TopicTable::all()) {
    TopicCounter c;
    c.spec = &spec;
    c.tap = TopicTable::open(session.participant(), spec, Delivery::BestEffort);
    topics.push_back(std::move(c));
  }
  return topics;
}

/// The matched-writer count of every topic, in table order (what discovery settles on).
std::vector<int> matchedCounts(const std::vector<TopicCounter>& topics) {
  std::vector<int> counts;
  counts.reserve(topics.size());
  for (const auto& t : topics) counts.push_back(t.tap->matchedWriters());
  return counts;
}

/// Takes every new sample into its topic's counter; returns when the first sample not written
/// by the monitor itself (`self`) was received, if one came in.
std::optional<SystemTime> takeSamples(std::vector<TopicCounter>& topics, const std::string& self) {
  std::optional<SystemTime> first;
  for (auto& t : topics) {
    for (const auto& s : t.tap->take(false)) {
      if (s.source != self) {
        if (!first) first = s.received;
        t.lastStep = std::max<long>(t.lastStep, s.step);
      }
      // The monitor's own heartbeat is counted (it is a writer), but it is not news. Samples
      // written before the window opens are dropped when it is counted.
      t.pending.push_back(s.written);
      ++t.total;
    }
  }
  return first;
}

/// One report: the header and a row per topic with the samples written in [start, end).
void printWindow(std::ostream& out, std::vector<TopicCounter>& topics, SystemTime start,
                 SystemTime end) {
  const double length_s = std::chrono::duration<double>(end - start).count();
  char line[256];
  std::snprintf(line, sizeof(line), "%-28s %-16s %-8s %7s %8s %9s %9s\n", "TOPIC", "TYPE", "QOS",
                "WRITERS", "SAMPLES", "RATE[Hz]", "LAST_STEP");
  out << line;
  for (auto& t : topics) {
    std::size_t n = 0;
    std::vector<SystemTime> keep;
    for (const auto& w : t.pending) {
      if (w >= start && w < end) ++n;
      if (w >= end) keep.push_back(w);
    }
    t.pending = std::move(keep);
    const std::string step = t.lastStep < 0 ? "-" : std::to_string(t.lastStep);
    std::snprintf(line, sizeof(line), "%-28s %-16s %-8s %7d %8zu %9.1f %9s\n", t.spec->name.c_str(),
                  t.spec->type.c_str(), kindText(t.spec->kind).c_str(), t.tap->matchedWriters(), n,
                  length_s > 0 ? n / length_s : 0.0, step.c_str());
    out << line;
  }
  out << std::flush;
}

}  // namespace

int TopicsCommand::run(const CommandLimits& limits) {
  using Clock = MonitorSession::Clock;
  std::vector<TopicCounter> topics = openCounters(session_);
  const auto window = std::chrono::duration_cast<SystemTime::duration>(
      std::chrono::duration<double>(options_.window_s));
  // Samples written up to this long before a window closes may still be on their way.
  const auto grace = std::chrono::milliseconds(50);
  // The first window opens only once discovery has settled: the matched-writer counts of every
  // topic unchanged for half a window (at most 0.5 s), and at the latest 2 s after the first
  // sample (writers that come and go, e.g. other monitors' status, never settle). A monitor that
  // has just joined matches the run's writers one participant at a time, and on a loaded machine
  // the last can come a second or more after the first sample; a window opened at that first
  // sample would count 0 samples for the topics of the late writers and print a rate of 0 for
  // topics that are busy (docs/monitor.md). If --duration ends first, the one report counts
  // from the first sample.
  const auto settle = std::chrono::duration_cast<Clock::duration>(
      std::min(window / 2,
               std::chrono::duration_cast<SystemTime::duration>(std::chrono::milliseconds(500))));
  const auto maxSettle = std::chrono::seconds(2);
  DiscoverySettle<std::vector<int>> discovery(std::vector<int>(topics.size(), -1), settle);
  bool gotSample = false;
  bool started = false;
  SystemTime windowStart, firstSample;
  Clock::time_point firstSampleSteady;
  long reports = 0;
  while (!limits.done(reports)) {
    session_.waitUntil(std::min(limits.end(), Clock::now() + std::chrono::milliseconds(100)),
                       limits.stopFlag());
    if (limits.stopped()) break;
    discovery.observe(matchedCounts(topics), Clock::now());
    const auto first = takeSamples(topics, session_.nodeName());
    if (first && !gotSample) {
      gotSample = true;
      firstSample = *first;
      firstSampleSteady = Clock::now();
    }
    limits.checkTimeout(gotSample, "no sample on any railcosim topic on domain " +
                                       std::to_string(options_.domain) + ", run '" +
                                       options_.runId + "'");
    const auto now = std::chrono::system_clock::now();
    const bool last = Clock::now() >= limits.end();
    if (!started) {
      if (!gotSample) continue;
      if (!discovery.settled(Clock::now(), firstSampleSteady + maxSettle) && !last) continue;
      started = true;
      windowStart = last ? firstSample : now;
      if (!last) continue;
    }
    if (now < windowStart + window + grace && !last) continue;
    const SystemTime windowEnd = last ? std::min(now, windowStart + window) : windowStart + window;
    if (reports > 0) out_ << "\n";
    printWindow(out_, topics, windowStart, windowEnd);
    ++reports;
    windowStart = windowEnd;
    if (last) break;
  }
  return 0;
}

}  // namespace railcosim::monitor
