#include "monitor/EchoCommand.hpp"

#include <ostream>

#include "monitor/FieldPath.hpp"
#include "monitor/TopicTable.hpp"
#include "monitor/UsageError.hpp"

namespace railcosim::monitor {

int EchoCommand::run(const CommandLimits& limits) {
  const TopicSpec& spec = TopicTable::find(options_.topic);
  std::vector<FieldPath> fields;
  for (const auto& f : options_.fields) fields.push_back(FieldPath::parse(f));
  auto tap = TopicTable::open(session_.participant(), spec, Delivery::Reliable);
  long printed = 0;
  while (!limits.done(printed)) {
    session_.waitUntil(
        std::min(limits.end(), MonitorSession::Clock::now() + std::chrono::milliseconds(500)),
        limits.stopFlag(), [&] { return tap->hasData(); });
    if (limits.stopped()) break;
    for (const auto& s : tap->take(true)) {
      if (limits.done(printed)) break;
      if (fields.empty()) {
        out_ << s.fields.render() << "---\n";
      } else {
        std::string line;
        for (const auto& f : fields) {
          std::string why;
          const FieldValue* v = s.fields.find(f, &why);
          if (v == nullptr) {
            throw UsageError("--field '" + f.text() + "' is not in " + spec.name + " (" +
                             spec.type + "): " + why);
          }
          line += (line.empty() ? "" : "  ") + f.text() + ": " + v->inlineText();
        }
        out_ << line << "\n";
      }
      out_ << std::flush;
      ++printed;
    }
    limits.checkTimeout(printed > 0, "no sample on " + spec.name + " (domain " +
                                         std::to_string(options_.domain) + ", run '" +
                                         options_.runId + "')");
  }
  return 0;
}

}  // namespace railcosim::monitor
