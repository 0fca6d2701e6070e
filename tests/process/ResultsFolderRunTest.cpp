// Process-level tests: results are never silently lost. Real coupled runs (run_case.sh, the
// verification nodes, a random DDS domain) whose results folder fills up, on a small tmpfs of
// their own and under a file-size limit, and a coupler killed by SIGKILL.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/ProcessRunner.hpp"

namespace railcosim::testing {
namespace {

namespace fs = std::filesystem;

/// The exit code of a coupler whose results folder could not be written (docs/protocol.md §6).
constexpr int kResultsWriteFailed = 74;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::size_t fields(const std::string& line) {
  return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

/// Every row of a CSV file has the header's number of fields and the file ends with a newline.
/// Returns the number of data rows.
std::size_t expectCompleteRows(const fs::path& p) {
  const std::string text = readFile(p);
  EXPECT_FALSE(text.empty()) << p;
  if (text.empty()) return 0;
  EXPECT_EQ(text.back(), '\n') << p << ": the last row is incomplete";
  std::istringstream in(text);
  std::string header;
  std::getline(in, header);
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    EXPECT_EQ(fields(line), fields(header)) << p << ", row " << rows;
  }
  return rows;
}

/// The lines of `text` that contain `needle`.
std::vector<std::string> linesWith(const std::string& text, const std::string& needle) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (l.find(needle) != std::string::npos) out.push_back(l);
  }
  return out;
}

class ResultsFolderRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir("results-run");
    domain_ = randomDomain();
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string caseFile(const std::string& name) {
    return sourceDir() + "/cases/verification/" + name;
  }
  /// The run_case.sh command line with this test's domain.
  std::string runCaseCommand(const std::string& caseName, const fs::path& out,
                             const std::string& extra) const {
    return "RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() + " " +
           caseFile(caseName) + " --domain " + std::to_string(domain_) + " --output " +
           out.string() + " " + extra;
  }

  /// What a run that ran out of room must leave: exit 74, one error line naming the file and
  /// the OS error, run.json "failed" with that error, complete CSV rows, the solver nodes ended
  /// by ABORT (exit 3). Returns the file the error names.
  fs::path expectFailedRun(const ProcessResult& r, const fs::path& out, const std::string& oserr,
                           const fs::path& outAsSeenByTheCoupler) {
    EXPECT_EQ(r.exitCode, kResultsWriteFailed) << r.output;
    const auto lines = linesWith(r.output, "cannot write ");
    EXPECT_EQ(lines.size(), 1u) << r.output;
    if (lines.empty()) return {};
    const std::string& line = lines.front();
    EXPECT_NE(line.find(oserr), std::string::npos) << line;
    const auto at = line.find("cannot write ") + 13;
    const fs::path named = line.substr(at, line.find(": ", at) - at);
    EXPECT_EQ(named.parent_path(), outAsSeenByTheCoupler) << line;

    const auto j = nlohmann::json::parse(readFile(out / "run.json"));  // valid JSON
    EXPECT_EQ(j["status"], "failed");
    EXPECT_NE(line.find(j["error"].get<std::string>()), std::string::npos)
        << "run.json error: " << j["error"] << "\nlog line: " << line;
    EXPECT_FALSE(fs::exists(out / ".run.json.reserve"));
    EXPECT_FALSE(fs::exists(out / ".run.json.tmp"));

    const std::size_t rows = expectCompleteRows(out / "timeseries.csv");
    EXPECT_GE(rows, j["steps_accepted"].get<std::size_t>() + 1);  // + the initial state
    EXPECT_GT(j["steps_accepted"].get<std::size_t>(), 0u);
    expectCompleteRows(out / "iterations.csv");
    expectCompleteRows(out / "residuals.csv");
    // The solver nodes were told to stop the usual way.
    EXPECT_NE(r.output.find("node 'fluid' exited with status 3"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("node 'dynamics' exited with status 3"), std::string::npos) << r.output;
    return named;
  }

  fs::path dir_;
  int domain_ = 0;
};

TEST_F(ResultsFolderRun, AFullDiskEndsTheRunWithExit74NamingTheFileAndRunJsonSaysFailed) {
  // A 256 KiB tmpfs in a private mount namespace (needs root, as CI has); the results are
  // copied out before the namespace and its tmpfs go away.
  const fs::path disk = dir_ / "disk";
  fs::create_directories(disk);
  const auto probe = runCommand("unshare -m mount -t tmpfs -o size=64k tmpfs " + disk.string(), 20);
  if (probe.exitCode != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here (" << probe.output
                 << "); the file-size-limit test covers the same path";
  }
  const fs::path out = dir_ / "out";
  const auto r = runCommand(
      "unshare -m bash -c \"mount -t tmpfs -o size=256k tmpfs " + disk.string() + " && " +
          runCaseCommand("added_mass_implicit.yaml", disk / "out", "--set run.t_end_s=60") +
          "; rc=\\$?; cp -a " + (disk / "out").string() + " " + out.string() + "; exit \\$rc\"",
      180);
  const fs::path named = expectFailedRun(r, out, "No space left on device", disk / "out");
  std::cout << "full disk: the error names " << named << "\n";
  const auto f = named.filename().string();
  EXPECT_TRUE(f == "timeseries.csv" || f == "iterations.csv" || f == "residuals.csv") << named;
}

TEST_F(ResultsFolderRun, AFileSizeLimitEndsTheRunWithExit74NamingTimeseries) {
  // ulimit -f 64: no file of the run may grow past 64 KiB. The explicit case writes one
  // residual row per step, so timeseries.csv (3 bodies, about 1.5 KiB a row) reaches it first.
  // Over UDP: the shared-memory transport's segment files are larger than the limit.
  const fs::path out = dir_ / "out";
  const auto r =
      runCommand("ulimit -f 64 && " + runCaseCommand("added_mass_explicit.yaml", out,
                                                     "--transport udp --set run.t_end_s=60"),
                 180);
  const fs::path named = expectFailedRun(r, out, "File too large", out);
  EXPECT_EQ(named, out / "timeseries.csv");
  EXPECT_LE(fs::file_size(out / "timeseries.csv"), 64u * 1024u);
}

TEST_F(ResultsFolderRun, ACouplerKilledBySignalIsRecordedInRunJsonByRunCase) {
  const fs::path out = dir_ / "killed";
  const std::string runId = "sigkill-" + std::to_string(domain_) + "-" + std::to_string(::getpid());
  std::thread runner([&] {
    const auto r = runCommand(runCaseCommand("added_mass_explicit.yaml", out,
                                             "--quiet --run-id " + runId + " --set run.t_end_s=60"),
                              120);
    std::ofstream(dir_ / "runner.txt") << r.exitCode << "\n" << r.output;
  });
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t rows = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::string ts = readFile(out / "timeseries.csv");
    rows = static_cast<std::size_t>(std::count(ts.begin(), ts.end(), '\n'));
    if (rows > 50) break;
  }
  const std::string coupler = "\"[c]oupler_node .*--run-id " + runId + "\"";
  if (rows <= 50) {
    runCommand("pkill -TERM -f -- \"[r]un-id " + runId + "\"", 10);
    runner.join();
    FAIL() << "the run did not get going within 60 s";
  }
  runCommand("pkill -KILL -f -- " + coupler, 10);
  runner.join();
  std::ifstream res(dir_ / "runner.txt");
  int code = 0;
  res >> code;
  const std::string output((std::istreambuf_iterator<char>(res)), std::istreambuf_iterator<char>());
  EXPECT_EQ(code, 128 + 9) << output;
  EXPECT_NE(output.find("coupler_node was killed by SIGKILL; recorded in"), std::string::npos)
      << output;
  const auto j = nlohmann::json::parse(readFile(out / "run.json"));
  EXPECT_EQ(j["status"], "killed");
  EXPECT_EQ(j["signal"], "SIGKILL");
  EXPECT_EQ(j["exit_status"], 137);
  EXPECT_EQ(j["run_id"], runId);  // the coupler's run.json, updated
  EXPECT_TRUE(j.contains("finished_utc"));
  EXPECT_FALSE(fs::exists(out / ".run.json.reserve"));
  EXPECT_GE(expectCompleteRows(out / "timeseries.csv"), 50u);
}

}  // namespace
}  // namespace railcosim::testing
