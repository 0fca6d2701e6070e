#include "app/CommandLine.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <vector>

#include <CLI/CLI.hpp>

namespace simple_dynamics::app {

namespace {
std::string env(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::string(v) : fallback;
}
int error(const std::string& message) {
  std::cerr << "simple_dynamics_node: error: " << message << "\n";
  return 2;
}
std::chrono::milliseconds toMs(double s) {
  return std::chrono::milliseconds(static_cast<long>(std::llround(s * 1e3)));
}

/// Command-line values that are checked and converted after parsing.
struct RawOptions {
  std::string domainText;
  double startup = 60.0, idle = 600.0, peer = 2.5;
  std::string checkpointDir;
};

void addOptions(CLI::App& cli, CommandLine& out, RawOptions& raw) {
  auto& p = out.adapter.participant;
  p.runId = env("RAILCOSIM_RUN_ID", "");
  raw.domainText = env("RAILCOSIM_DOMAIN", "0");
  p.transport = env("RAILCOSIM_TRANSPORT", "shm");
  p.nodeName = "dynamics";
  p.profilesFile = env("RAILCOSIM_PROFILES", "");
  cli.add_option("--run-id", p.runId, "run id (DDS partition railcosim.<id>)");
  cli.add_option("--domain", raw.domainText, "DDS domain 0..232");
  cli.add_option("--transport", p.transport, "shm | udp | ds");
  cli.add_option("--name", p.nodeName, "node name on railcosim/status");
  cli.add_option("--discovery-server", p.discoveryServer, "IP:PORT of the Discovery Server (ds)");
  cli.add_option("--profiles", p.profilesFile, "Fast DDS XML profiles (railcosim_<transport>)");
  cli.add_option("--log-level", out.logLevel, "trace | debug | info | warn | error");
  cli.add_option("--startup-timeout", raw.startup, "seconds to wait for the case");
  cli.add_option("--idle-timeout", raw.idle, "seconds to wait for the coupler's next command");
  cli.add_option("--peer-timeout", raw.peer, "seconds of coupler silence before giving up");
  cli.add_option("--check", out.check, "validate CASE's sections for this node and exit");
  raw.checkpointDir = env("RAILCOSIM_CHECKPOINT_DIR", "checkpoints");
  cli.add_option("--checkpoint-dir", raw.checkpointDir,
                 "folder on this host for the node's checkpoint state files; env "
                 "RAILCOSIM_CHECKPOINT_DIR");
  p.securityDir = env("RAILCOSIM_SECURITY", "");
  cli.add_option("--security", p.securityDir,
                 "DDS-Security folder (launch_scripts/make_security.sh); env RAILCOSIM_SECURITY");
  cli.add_option("--identity", p.identity, "identity in the --security folder (default dynamics)");
}

/// Checks the participant options and sets the domain; the error message, or "" if they hold.
std::string checkParticipant(const std::string& domainText, CommandLine& out) {
  auto& p = out.adapter.participant;
  if (p.runId.empty()) return "--run-id is required (or set RAILCOSIM_RUN_ID)";
  if (p.runId.size() > 48 || !std::regex_match(p.runId, std::regex("[A-Za-z0-9_.-]+"))) {
    return "--run-id '" + p.runId + "': letters, digits, '-', '_', '.', at most 48";
  }
  if (!std::regex_match(domainText, std::regex("[0-9]{1,3}")) || std::stoi(domainText) > 232) {
    return "--domain '" + domainText + "': allowed 0..232";
  }
  p.domain = std::stoi(domainText);
  if (p.transport != "shm" && p.transport != "udp" && p.transport != "ds") {
    return "--transport '" + p.transport + "': allowed shm, udp, ds";
  }
  if (p.nodeName.empty() || p.nodeName.size() > 64) return "--name: 1..64 characters";
  if (!std::regex_match(p.discoveryServer, std::regex("[0-9.]+:[0-9]{1,5}"))) {
    return "--discovery-server '" + p.discoveryServer + "': expected IP:PORT";
  }
  if (!std::regex_match(out.logLevel, std::regex("trace|debug|info|warn|error"))) {
    return "--log-level '" + out.logLevel + "': allowed trace, debug, info, warn, error";
  }
  return "";
}

/// Checks the identity and the DDS-Security files and makes the folder absolute; the error
/// message, or "" if they hold. The plugins' own errors are terse: name a missing or unreadable
/// file here.
std::string checkSecurity(dds::ParticipantOptions& p) {
  if (!std::regex_match(p.identity, std::regex("[A-Za-z0-9_.-]{1,48}")) || p.identity == "." ||
      p.identity == "..") {
    return "--identity '" + p.identity + "': 1 to 48 letters, digits, '-', '_', '.'";
  }
  p.securityDir = std::filesystem::absolute(p.securityDir).lexically_normal().string();
  const std::vector<std::string> files = {"ca.pem", "governance.smime", p.identity + "/cert.pem",
                                          p.identity + "/key.pem",
                                          p.identity + "/permissions.smime"};
  for (const auto& f : files) {
    const std::string path = p.securityDir + "/" + f;
    if (!std::filesystem::is_regular_file(path)) {
      return "security file '" + path + "' is missing";
    }
    if (!std::ifstream(path).good()) return "security file '" + path + "' is unreadable";
  }
  return "";
}

}  // namespace

int parseCommandLine(int argc, char** argv, CommandLine& out) {
  CLI::App cli{
      "simple_dynamics_node: car bodies on linear secondary suspension over bogies that "
      "follow the track irregularity (dynamics role of docs/protocol.md)"};
  auto& p = out.adapter.participant;
  RawOptions raw;
  addOptions(cli, out, raw);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    cli.exit(e);
    return 0;
  } catch (const CLI::ParseError& e) {
    return error(e.what());
  }
  if (!out.check.empty()) return -1;
  if (const std::string e = checkParticipant(raw.domainText, out); !e.empty()) return error(e);
  for (const auto& [name, value] :
       {std::pair<const char*, double>{"--startup-timeout", raw.startup},
        {"--idle-timeout", raw.idle},
        {"--peer-timeout", raw.peer}}) {
    if (!std::isfinite(value) || value <= 0.0 || value > 1e6) {
      return error(std::string(name) + " must be a positive number of seconds");
    }
  }
  if (!p.securityDir.empty()) {
    if (const std::string e = checkSecurity(p); !e.empty()) return error(e);
  }
  out.adapter.startupTimeout = toMs(raw.startup);
  out.adapter.idleTimeout = toMs(raw.idle);
  out.adapter.peerTimeout = toMs(raw.peer);
  out.adapter.checkpointDir = raw.checkpointDir;
  return -1;
}

}  // namespace simple_dynamics::app
