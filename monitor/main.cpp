// railcosim-monitor: watch a run from another terminal or host (docs/monitor.md).
#include <unistd.h>

#include <cassert>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>

#include "common/app/ExitWatchdog.hpp"
#include "common/app/NodeOptions.hpp"
#include "common/dds/DdsError.hpp"
#include "monitor/Command.hpp"
#include "monitor/CommandLimits.hpp"
#include "monitor/EchoCommand.hpp"
#include "monitor/HzCommand.hpp"
#include "monitor/MonitorOptions.hpp"
#include "monitor/MonitorSession.hpp"
#include "monitor/NodesCommand.hpp"
#include "monitor/TopCommand.hpp"
#include "monitor/TopicsCommand.hpp"
#include "monitor/UsageError.hpp"

namespace {

using railcosim::monitor::Command;
using railcosim::monitor::CommandKind;
using railcosim::monitor::MonitorOptions;
using railcosim::monitor::MonitorSession;

constexpr int kExitRuntime = 1;
constexpr int kExitUsage = 2;
constexpr int kExitNoData = 3;

std::string envOr(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::string(v) : fallback;
}

void addShared(CLI::App& app, MonitorOptions& o) {
  app.add_option("--run-id", o.runId,
                 "run to watch, or a pattern with * and ? ('*' = every run); env RAILCOSIM_RUN_ID")
      ->capture_default_str();
  app.add_option("--domain", o.domain, "DDS domain id 0..232; env RAILCOSIM_DOMAIN")
      ->capture_default_str();
  app.add_option("--transport", o.transport, "shm | udp | ds; env RAILCOSIM_TRANSPORT")
      ->capture_default_str();
  app.add_option("--discovery-server", o.discoveryServer, "IP:PORT for --transport ds")
      ->capture_default_str();
  app.add_option("--profiles", o.profiles, "Fast DDS XML profiles file (default: the repo's)");
  app.add_option("--name", o.name, "own node name on railcosim/status (default monitor-<pid>)");
  app.add_option("--duration", o.duration_s, "[s] stop after this long (0 = no limit)")
      ->capture_default_str();
  app.add_option("--count", o.count,
                 "stop after N samples (echo) or N reports/refreshes (others); 0 = no limit")
      ->capture_default_str();
  app.add_option("--timeout", o.timeout_s, "[s] give up (exit 3) if nothing arrives; 0 = never")
      ->capture_default_str();
  o.security = std::getenv("RAILCOSIM_SECURITY") ? std::getenv("RAILCOSIM_SECURITY") : "";
  app.add_option("--security", o.security,
                 "DDS-Security folder of launch_scripts/make_security.sh; env RAILCOSIM_SECURITY");
  app.add_option("--identity", o.identity, "identity in the --security folder")
      ->capture_default_str();
  app.add_option("--log-level", o.logLevel, "trace|debug|info|warn|error|off")
      ->capture_default_str();
}

/// The registry of subcommands: the name on the command line is toString(kind).
struct Subcommand {
  CommandKind kind;
  const char* help;
  std::unique_ptr<Command> (*make)(MonitorSession&, const MonitorOptions&, std::ostream&);
};

template <class C>
std::unique_ptr<Command> make(MonitorSession& s, const MonitorOptions& o, std::ostream& out) {
  return std::make_unique<C>(s, o, out);
}

std::unique_ptr<Command> makeTop(MonitorSession& s, const MonitorOptions& o, std::ostream& out) {
  return std::make_unique<railcosim::monitor::TopCommand>(s, o, out, isatty(STDOUT_FILENO) != 0);
}

/// Every subcommand, in the order --help lists them.
const Subcommand kSubcommands[] = {
    {CommandKind::Nodes, "nodes of the run: role, state, host, pid, heartbeat age, step",
     make<railcosim::monitor::NodesCommand>},
    {CommandKind::Topics, "railcosim topics with writers and sample rates",
     make<railcosim::monitor::TopicsCommand>},
    {CommandKind::Echo, "print decoded samples of a topic", make<railcosim::monitor::EchoCommand>},
    {CommandKind::Hz, "rate of a topic and statistics of its intervals",
     make<railcosim::monitor::HzCommand>},
    {CommandKind::Top, "live view: step, time, iterations, residuals, loads, motions, nodes",
     makeTop},
};

const Subcommand& subcommand(CommandKind kind) {
  for (const auto& s : kSubcommands) {
    if (s.kind == kind) return s;
  }
  assert(false && "every CommandKind is in kSubcommands");
  return kSubcommands[0];
}

/// The options from the environment; an exit status if one is bad.
std::optional<int> readEnvironment(MonitorOptions& o) {
  o.runId = envOr("RAILCOSIM_RUN_ID", "*");
  o.transport = envOr("RAILCOSIM_TRANSPORT", "shm");
  o.discoveryServer = envOr("RAILCOSIM_DISCOVERY_SERVER", o.discoveryServer);
  const std::string domainEnv = envOr("RAILCOSIM_DOMAIN", "0");
  try {
    o.domain = std::stoi(domainEnv);
  } catch (const std::exception&) {
    std::cerr << "railcosim-monitor: error: RAILCOSIM_DOMAIN '" << domainEnv
              << "' is not a number\n";
    return kExitUsage;
  }
  return std::nullopt;
}

/// The subcommands of kSubcommands with their own options; parsing one sets o.command.
void addSubcommands(CLI::App& app, MonitorOptions& o) {
  std::map<CommandKind, CLI::App*> sub;
  for (const auto& s : kSubcommands) {
    sub[s.kind] = app.add_subcommand(toString(s.kind), s.help);
    sub[s.kind]->callback([&o, kind = s.kind] { o.command = kind; });
  }
  for (auto kind : {CommandKind::Nodes, CommandKind::Topics, CommandKind::Hz}) {
    sub[kind]
        ->add_option("--window", o.window_s, "[s] length of one report window")
        ->capture_default_str();
  }
  for (auto kind : {CommandKind::Echo, CommandKind::Hz}) {
    sub[kind]
        ->add_option("topic", o.topic, "topic, e.g. railcosim/coupling (or just coupling)")
        ->required();
  }
  sub[CommandKind::Echo]->add_option("--field", o.fields,
                                     "print only this field, e.g. header.step or bodies[0].acc[2]");
  sub[CommandKind::Top]
      ->add_option("--refresh", o.refresh_s, "[s] refresh period")
      ->capture_default_str();
  sub[CommandKind::Top]->add_flag("--once", o.once,
                                  "print one snapshot once data has arrived, then exit");
}

/// Parses and validates the command line into o; an exit status if the program ends here
/// (--help, or a usage error, printed).
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv, MonitorOptions& o) {
  bool countGiven = false;
  try {
    app.parse(argc, argv);
    countGiven = app.count("--count") > 0;
    validate(o);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "railcosim-monitor: error: " << e.what() << " (see --help)\n";
    return kExitUsage;
  } catch (const railcosim::monitor::UsageError& e) {
    std::cerr << "railcosim-monitor: error: " << e.what() << "\n";
    return kExitUsage;
  }
  // nodes and topics print one table unless told to go on.
  if (!countGiven && o.duration_s == 0 &&
      (o.command == CommandKind::Nodes || o.command == CommandKind::Topics)) {
    o.count = 1;
  }
  return std::nullopt;
}

/// Runs the chosen subcommand; its exit status, or that of the error it ended with (printed).
int runCommand(const MonitorOptions& o, const std::atomic<bool>& stop) {
  using namespace railcosim::monitor;
  try {
    railcosim::app::ExitWatchdog teardown("railcosim-monitor");  // outlives the session
    MonitorSession session(o);
    const CommandLimits limits(o, stop);
    const auto command = subcommand(o.command).make(session, o, std::cout);
    const int code = command->run(limits);
    std::cout.flush();
    teardown.arm(code);
    return code;
  } catch (const UsageError& e) {
    std::cerr << "railcosim-monitor: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const NoDataError& e) {
    std::cerr << "railcosim-monitor: " << e.what() << "\n";
    return kExitNoData;
  } catch (const std::exception& e) {
    std::cerr << "railcosim-monitor: error: " << e.what() << "\n";
    return kExitRuntime;
  }
}

}  // namespace

int main(int argc, char** argv) {
  MonitorOptions o;
  if (const auto status = readEnvironment(o)) return *status;

  CLI::App app{"railcosim-monitor: watch a railcosim run (docs/monitor.md)"};
  app.require_subcommand(1, 1);
  app.fallthrough();
  addShared(app, o);
  addSubcommands(app, o);
  if (const auto status = parseCommandLine(app, argc, argv, o)) return *status;

  try {
    railcosim::app::setupLogging(o.name.empty() ? "monitor" : o.name, o.logLevel);
  } catch (const std::exception& e) {
    std::cerr << "railcosim-monitor: error: " << e.what() << "\n";
    return kExitUsage;
  }
  return runCommand(o, railcosim::app::installStopSignals());
}
