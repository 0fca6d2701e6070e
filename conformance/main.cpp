// railcosim-conformance: plays the coupler for a dynamics-role executable and reports PASS/FAIL
// per check of docs/protocol.md (docs/writing-a-node.md, "The conformance test").
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "common/dds/SecurityFiles.hpp"
#include "conformance/CheckReport.hpp"
#include "conformance/ConformanceDriver.hpp"

namespace {

using railcosim::conformance::CheckReport;
using railcosim::conformance::ConformanceDriver;
using railcosim::conformance::DriverOptions;

constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;

void addOptions(CLI::App& cli, DriverOptions& o) {
  cli.add_option("--node", o.nodeCommand,
                 "the node's command line; the driver appends --run-id --domain --transport --name")
      ->required();
  cli.add_option("--case", o.caseFile, "a small case the node accepts")->required();
  cli.add_option("--domain", o.domain, "DDS domain 0..232 (default: random 1..200)");
  cli.add_option("--transport", o.transport, "shm | udp | ds");
  cli.add_option("--discovery-server", o.discoveryServer, "IP:PORT (transport ds)");
  cli.add_option("--log-dir", o.logDir, "folder for the node's logs (default: a temp folder)");
  cli.add_option("--steps", o.steps, "steps of the main session (1..100)");
  cli.add_option("--startup-timeout", o.startupTimeout_s, "seconds for the node to be READY");
  cli.add_option("--answer-timeout", o.answerTimeout_s, "seconds for one answer");
  cli.add_option("--security", o.security,
                 "DDS-Security folder of make_security.sh: the driver runs as 'coupler', the node "
                 "gets --security (identity: its role)");
}

int usageError(const std::string& m) {
  std::cerr << "railcosim-conformance: error: " << m << "\n";
  return kExitUsage;
}

/// Checks the parsed options (the --security folder made absolute); the exit status of a usage
/// error, printed.
std::optional<int> validate(DriverOptions& o) {
  if (o.domain > 232) {
    return usageError("--domain " + std::to_string(o.domain) + ": allowed 0..232");
  }
  if (o.transport != "shm" && o.transport != "udp" && o.transport != "ds") {
    return usageError("--transport '" + o.transport + "': allowed shm, udp, ds");
  }
  if (o.steps < 1 || o.steps > 100) return usageError("--steps: allowed 1..100");
  if (!(o.startupTimeout_s > 0.0) || !(o.answerTimeout_s > 0.0)) {
    return usageError("--startup-timeout and --answer-timeout must be positive seconds");
  }
  if (!std::filesystem::is_regular_file(o.caseFile)) {
    return usageError("--case '" + o.caseFile + "' is not a file");
  }
  if (!o.security.empty()) {
    o.security = std::filesystem::absolute(o.security).string();
    try {  // every file the driver will use, checked first
      railcosim::dds::SecurityFiles(o.security, "coupler").check();
    } catch (const std::exception& e) {
      return usageError(e.what());
    }
  }
  return std::nullopt;
}

/// The last 8 lines of every node log in logDir, after a failed run whose logs are removed.
void printLogTails(const std::string& logDir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(logDir, ec)) {
    std::ifstream in(entry.path());
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    std::cout << "--- " << entry.path().filename().string() << " (last lines)\n";
    for (std::size_t i = lines.size() > 8 ? lines.size() - 8 : 0; i < lines.size(); ++i) {
      std::cout << lines[i] << "\n";
    }
  }
}

/// Runs every check and prints the verdict; the exit status.
int runChecks(const DriverOptions& o, bool tempLogs) {
  CheckReport report(std::cout);
  bool ok = false;
  try {
    std::cout << "conformance of '" << o.nodeCommand << "' with " << o.caseFile << " (domain "
              << (o.domain < 0 ? std::string("random") : std::to_string(o.domain)) << ", "
              << o.transport << "), node logs in " << o.logDir << std::endl;
    ConformanceDriver driver(o, report);
    ok = driver.run();
  } catch (const std::exception& e) {
    std::cerr << "railcosim-conformance: error: " << e.what() << "\n";
    return kExitUsage;
  }
  std::cout << (ok ? "CONFORMANCE PASSED: " : "CONFORMANCE FAILED: ") << report.summary()
            << std::endl;
  if (tempLogs) {
    // Temporary logs never stay behind; on failure their last lines go to the report first.
    if (!ok) printLogTails(o.logDir);
    std::error_code ec;
    std::filesystem::remove_all(o.logDir, ec);
  }
  return ok ? 0 : kExitFailed;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"railcosim-conformance: conformance test of a dynamics-role node"};
  DriverOptions o;
  addOptions(cli, o);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : kExitUsage;
  }
  if (const auto status = validate(o)) return *status;
  bool tempLogs = false;
  if (o.logDir.empty()) {
    o.logDir = (std::filesystem::temp_directory_path() /
                ("railcosim-conformance-" + std::to_string(::getpid())))
                   .string();
    tempLogs = true;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.logDir, ec);
  if (ec) return usageError("--log-dir '" + o.logDir + "' cannot be created");
  spdlog::set_level(spdlog::level::warn);
  return runChecks(o, tempLogs);
}
