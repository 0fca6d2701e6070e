#include "monitor/NodeTable.hpp"

#include <algorithm>
#include <cstdio>

#include "common/dds/PeerDirectory.hpp"
#include "common/dds/TopicNames.hpp"

namespace railcosim::monitor {

NodeTable::NodeTable(dds::Participant& participant)
    : reader_(participant, dds::topic::kStatus, dds::TopicKind::Status) {}

std::size_t NodeTable::poll() {
  const auto samples = reader_.takeAll();
  for (const auto& t : samples) {
    const auto& s = t.sample;
    NodeRow& r = rows_[{s.header().run_id().to_string(), s.node().to_string()}];
    r.runId = s.header().run_id().to_string();
    r.node = s.node().to_string();
    r.role = s.role();
    r.state = s.state();
    r.message = s.message().to_string();
    r.host = s.host().to_string();
    r.pid = s.pid();
    r.step = s.header().step();
    r.iteration = s.header().iteration();
    r.time_s = s.header().time_s();
    r.wall_time_s = s.wall_time_s();
    r.heartbeat = s.heartbeat();
    r.written = t.written;
  }
  return samples.size();
}

std::vector<NodeRow> NodeTable::rows() const {
  std::vector<NodeRow> out;
  for (const auto& [key, r] : rows_) out.push_back(r);
  // Runs in name order, monitors (whose run id is the pattern they watch) last.
  std::stable_sort(out.begin(), out.end(), [](const NodeRow& a, const NodeRow& b) {
    const bool am = a.role == msg::ROLE_MONITOR, bm = b.role == msg::ROLE_MONITOR;
    if (am != bm) return bm;
    if (a.runId != b.runId) return a.runId < b.runId;
    if (a.role != b.role) return a.role < b.role;
    return a.node < b.node;
  });
  return out;
}

double NodeTable::age_s(const NodeRow& row, SystemTime now) {
  return std::max(0.0, std::chrono::duration<double>(now - row.written).count());
}

bool NodeTable::lost(const NodeRow& row, SystemTime now) {
  const bool ended = row.state == msg::STATE_FINISHED || row.state == msg::STATE_ABORTED ||
                     row.state == msg::STATE_ERROR;
  return !ended && age_s(row, now) > 2.5;
}

std::string NodeTable::render(const std::vector<NodeRow>& rows, SystemTime now, bool showRun) {
  std::string out;
  char line[512];
  const auto add = [&](const char* run, const char* node, const char* role, const char* state,
                       const char* host, const char* pid, const char* step, const char* iter,
                       const char* time, const char* age, const char* message) {
    if (showRun) {
      std::snprintf(line, sizeof(line), "%-16s ", run);
      out += line;
    }
    std::snprintf(line, sizeof(line), "%-16s %-8s %-11s %-12s %7s %7s %5s %10s %7s  %s", node, role,
                  state, host, pid, step, iter, time, age, message);
    std::string l(line);
    l.erase(l.find_last_not_of(' ') + 1);
    out += l + "\n";
  };
  add("RUN", "NODE", "ROLE", "STATE", "HOST", "PID", "STEP", "ITER", "TIME[s]", "AGE[s]",
      "MESSAGE");
  for (const auto& r : rows) {
    char pid[24], step[16], iter[16], time[32], age[32];
    std::snprintf(pid, sizeof(pid), "%ld", r.pid);
    std::snprintf(step, sizeof(step), "%u", r.step);
    if (r.iteration == msg::INITIAL_ITERATION) {
      std::snprintf(iter, sizeof(iter), "-");
    } else {
      std::snprintf(iter, sizeof(iter), "%u", r.iteration);
    }
    std::snprintf(time, sizeof(time), "%.4f", r.time_s);
    std::snprintf(age, sizeof(age), "%.1f", age_s(r, now));
    std::string state = dds::toString(r.state);
    if (lost(r, now)) state += "(lost)";
    std::string message = r.message.size() > 60 ? r.message.substr(0, 57) + "..." : r.message;
    add(r.runId.c_str(), r.node.c_str(), dds::toString(r.role).c_str(), state.c_str(),
        r.host.c_str(), pid, step, iter, time, age, message.c_str());
  }
  return out;
}

}  // namespace railcosim::monitor
