#include "monitor/MonitorOptions.hpp"

#include <cctype>
#include <cmath>

#include "common/dds/DdsError.hpp"
#include "common/dds/SecurityFiles.hpp"
#include "monitor/FieldPath.hpp"
#include "monitor/TopicTable.hpp"
#include "monitor/UsageError.hpp"

namespace railcosim::monitor {
namespace {

void checkSeconds(const char* option, double v, double min, double max, bool zeroAllowed) {
  if (!std::isfinite(v) || (v == 0.0 && !zeroAllowed) || (v != 0.0 && (v < min || v > max))) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "%s %g: allowed %s%g to %g seconds", option, v,
                  zeroAllowed ? "0 (no limit) or " : "", min, max);
    throw UsageError(buf);
  }
}

}  // namespace

void validate(const MonitorOptions& o) {
  if (o.domain < 0 || o.domain > 232) {
    throw UsageError("--domain " + std::to_string(o.domain) + ": allowed 0..232");
  }
  if (o.transport != "shm" && o.transport != "udp" && o.transport != "ds") {
    throw UsageError("--transport '" + o.transport + "': allowed shm, udp, ds");
  }
  if (o.runId.empty() || o.runId.size() > 48) {
    throw UsageError("--run-id '" + o.runId + "': 1 to 48 characters required ('*' = every run)");
  }
  for (char c : o.runId) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ||
          c == '*' || c == '?')) {
      throw UsageError("--run-id '" + o.runId +
                       "': only letters, digits, '-', '_', '.' and the wildcards '*', '?'");
    }
  }
  if (o.name.size() > 60) throw UsageError("--name: at most 60 characters");
  checkSeconds("--duration", o.duration_s, 0.01, 1.0e7, true);
  checkSeconds("--timeout", o.timeout_s, 0.1, 1.0e7, true);
  checkSeconds("--window", o.window_s, 0.1, 3600.0, false);
  checkSeconds("--refresh", o.refresh_s, 0.05, 3600.0, false);
  if (o.count < 0 || o.count > 1000000000L) {
    throw UsageError("--count " + std::to_string(o.count) +
                     ": allowed 1..1000000000 (0 = no limit)");
  }
  if (o.command == CommandKind::Echo || o.command == CommandKind::Hz) {
    if (o.topic.empty()) throw UsageError(toString(o.command) + ": a TOPIC is required");
    TopicTable::find(o.topic);
  }
  for (const auto& f : o.fields) FieldPath::parse(f);
  if (!o.security.empty()) {
    try {  // every security file checked first, named in a one-line usage error
      dds::SecurityFiles(o.security, o.identity).check();
    } catch (const dds::DdsError& e) {
      throw UsageError(e.what());
    }
  }
}

dds::DdsSettings toDdsSettings(const MonitorOptions& o) {
  dds::DdsSettings s;
  s.domainId = o.domain;
  s.transport = dds::parseTransport(o.transport);
  s.discoveryServer = o.discoveryServer;
  s.profilesFile = o.profiles;
  s.runId = o.runId;
  s.securityDir = o.security;
  s.identity = o.identity;
  return s;
}

std::string toString(CommandKind c) {
  switch (c) {
    case CommandKind::Nodes:
      return "nodes";
    case CommandKind::Topics:
      return "topics";
    case CommandKind::Echo:
      return "echo";
    case CommandKind::Hz:
      return "hz";
    case CommandKind::Top:
      return "top";
  }
  return "?";
}

}  // namespace railcosim::monitor
