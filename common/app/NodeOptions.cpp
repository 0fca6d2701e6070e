#include "common/app/NodeOptions.hpp"

#include <cctype>
#include <csignal>
#include <cstdlib>
#include <stdexcept>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "common/config/ConfigError.hpp"
#include "common/dds/DdsError.hpp"
#include "common/dds/SecurityFiles.hpp"

namespace railcosim::app {
namespace {

std::atomic<bool> gStop{false};  // written only by the signal handler

extern "C" void onStopSignal(int) {
  gStop.store(true);
}

std::string envOr(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::string(v) : fallback;
}

}  // namespace

void addNodeOptions(CLI::App& app, NodeOptions& o, const std::string& defaultName,
                    bool runIdRequired) {
  o.name = defaultName;
  o.runId = envOr("RAILCOSIM_RUN_ID", "");
  o.domain = std::atoi(envOr("RAILCOSIM_DOMAIN", "0").c_str());
  o.transport = envOr("RAILCOSIM_TRANSPORT", "shm");
  o.discoveryServer = envOr("RAILCOSIM_DISCOVERY_SERVER", o.discoveryServer);
  app.add_option("--name", o.name, "node name shown on railcosim/status")->capture_default_str();
  auto* run = app.add_option("--run-id", o.runId, "run id (DDS partition); env RAILCOSIM_RUN_ID");
  if (runIdRequired && o.runId.empty()) run->required();
  app.add_option("--domain", o.domain, "DDS domain id 0..232; env RAILCOSIM_DOMAIN")
      ->capture_default_str();
  app.add_option("--transport", o.transport,
                 "shm (one host) | udp | ds (Discovery Server client); env RAILCOSIM_TRANSPORT")
      ->capture_default_str();
  app.add_option("--discovery-server", o.discoveryServer,
                 "Discovery Server IP:PORT for --transport ds")
      ->capture_default_str();
  app.add_option("--profiles", o.profiles, "Fast DDS XML profiles file (default: the repo's)");
  app.add_option("--log-level", o.logLevel, "trace|debug|info|warn|error")->capture_default_str();
  app.add_option("--startup-timeout", o.startupTimeout_s, "[s] wait for the case / the peers")
      ->capture_default_str();
  app.add_option("--idle-timeout", o.idleTimeout_s, "[s] wait for the coupler's next command")
      ->capture_default_str();
  app.add_option("--peer-timeout", o.peerTimeout_s, "[s] heartbeat silence = peer lost")
      ->capture_default_str();
  o.security = envOr("RAILCOSIM_SECURITY", "");
  o.identity.clear();
  app.add_option("--security", o.security,
                 "DDS-Security folder of launch_scripts/make_security.sh (authenticated, "
                 "access-controlled, encrypted); env RAILCOSIM_SECURITY; default: plain DDS");
  app.add_option("--identity", o.identity,
                 "identity (sub-folder) in the --security folder; default: the node's role");
}

void addSolverNodeOptions(CLI::App& app, NodeOptions& o) {
  app.add_option("--answer-on", o.answerOn,
                 "thread that answers a sub-iteration: listener (the DDS thread that delivers "
                 "it, lowest latency) | main (DDS keeps receiving during a long advance)")
      ->capture_default_str();
  o.checkpointDir = envOr("RAILCOSIM_CHECKPOINT_DIR", o.checkpointDir);
  app.add_option("--checkpoint-dir", o.checkpointDir,
                 "folder on this host for the node's checkpoint state files (docs/restart.md); "
                 "env RAILCOSIM_CHECKPOINT_DIR")
      ->capture_default_str();
}

dds::DdsSettings toDdsSettings(const NodeOptions& o) {
  dds::DdsSettings s;
  if (o.domain < 0 || o.domain > 232) {
    throw config::ConfigError("--domain " + std::to_string(o.domain) + ": allowed 0..232");
  }
  if (o.transport != "shm" && o.transport != "udp" && o.transport != "ds") {
    throw config::ConfigError("--transport '" + o.transport + "': allowed shm, udp, ds");
  }
  if (o.runId.empty() || o.runId.size() > 48) {
    throw config::ConfigError("--run-id '" + o.runId + "': 1 to 48 characters required");
  }
  for (char c : o.runId) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) {
      throw config::ConfigError("--run-id '" + o.runId +
                                "': only letters, digits, '-', '_' and '.' are allowed");
    }
  }
  if (!(o.startupTimeout_s > 0) || !(o.idleTimeout_s > 0) || !(o.peerTimeout_s > 0)) {
    throw config::ConfigError("timeouts must be positive numbers of seconds");
  }
  s.domainId = o.domain;
  s.transport = dds::parseTransport(o.transport);
  s.discoveryServer = o.discoveryServer;
  s.profilesFile = o.profiles;
  s.runId = o.runId;
  if (!o.security.empty()) {
    if (o.identity.empty()) {
      throw config::ConfigError("--security needs --identity NAME (an identity of the folder)");
    }
    if (o.identity.size() > 48 ||
        o.identity.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                     "0123456789-_.") != std::string::npos ||
        o.identity == "." || o.identity == "..") {
      throw config::ConfigError("--identity '" + o.identity +
                                "': 1 to 48 letters, digits, '-', '_' or '.'");
    }
    s.securityDir = o.security;
    s.identity = o.identity;
    try {  // every file checked before anything starts: a bad one is a usage error (exit 2)
      dds::SecurityFiles(s.securityDir, s.identity).check();
    } catch (const dds::DdsError& e) {
      throw config::ConfigError(e.what());
    }
  }
  return s;
}

dds::AnswerThread answerThreadOf(const NodeOptions& o) {
  try {
    return dds::parseAnswerThread(o.answerOn);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(std::string("--answer-on ") + e.what());
  }
}

void setupLogging(const std::string& nodeName, const std::string& level) {
  auto logger = spdlog::stderr_color_mt(nodeName);
  const auto lvl = spdlog::level::from_str(level);
  if (lvl == spdlog::level::off && level != "off") {
    throw config::ConfigError("--log-level '" + level +
                              "': allowed trace, debug, info, warn, error, off");
  }
  logger->set_level(lvl);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  spdlog::set_default_logger(logger);
  spdlog::flush_on(spdlog::level::info);
}

const std::atomic<bool>& installStopSignals() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  return gStop;
}

}  // namespace railcosim::app
