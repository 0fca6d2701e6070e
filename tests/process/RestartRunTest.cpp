// Checkpoint and restart with the three real nodes (issue #15, docs/restart.md) on the paper's
// implicit IQN-ILS case (cases/paper/coupled_implicit.yaml), shortened to 1 s with a checkpoint
// every 100 steps: a run whose dynamics node or coupler is killed after a checkpoint, restarted,
// ends with a timeseries.csv byte-identical to an uninterrupted run and the same iterations.csv
// and residuals.csv apart from their wall-time columns; a finished run extended to a later
// t_end_s gives the rows of one longer run (also on the flexible slab track); damaged checkpoints
// and changed cases are refused.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/ProcessRunner.hpp"
#include "tests/support/ResultsFiles.hpp"

namespace railcosim::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCase = "/cases/paper/coupled_implicit.yaml";
constexpr const char* kCheckpoints = " --set coupling.checkpoint.interval_steps=100";

std::string env() {
  return "RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " ";
}

ProcessResult runFresh(const fs::path& out, double tEnd, const std::string& extra = "") {
  return runCommand(env() + runCase() + " " + sourceDir() + kCase + " --quiet --domain " +
                        std::to_string(randomDomain()) + " --output " + out.string() +
                        " --set run.t_end_s=" + std::to_string(tEnd) + kCheckpoints + " " + extra,
                    240);
}

ProcessResult restart(const fs::path& dir, const std::string& extra = "") {
  return runCommand(env() + runCase() + " --restart " + dir.string() + " --quiet --domain " +
                        std::to_string(randomDomain()) + " " + extra,
                    240);
}

/// Starts a 1 s run, waits until the checkpoint of step 199 is complete, kills `victim` (the
/// regex of its command line, unique by the run id) with SIGKILL and waits for run_case.sh.
ProcessResult runAndKill(const fs::path& out, const std::string& victim) {
  // Unique per test process: two of these tests run at once under ctest -j, and a shared run id
  // let one test's pgrep kill the other's node (seen once: 1 in 200 with a random number alone).
  const std::string runId = "kill-" + victim.substr(0, 3) + "-" + std::to_string(::getpid()) + "-" +
                            std::to_string(randomDomain());
  const std::string marker = (out / "checkpoints/coupler/step-000000199.state").string();
  std::string pattern = victim;
  pattern.insert(0, "[").insert(2, "]");  // "[d]ynamics_node": never matches this shell itself
  const std::string script =
      env() + runCase() + " " + sourceDir() + kCase + " --quiet --domain " +
      std::to_string(randomDomain()) + " --run-id " + runId + " --output " + out.string() +
      " --set run.t_end_s=1.0" + kCheckpoints + " & rc=$!; " + "for i in $(seq 1 1200); do [ -f " +
      marker + " ] && break; sleep 0.05; done; " + "victim=$(pgrep -f -- \"" + pattern +
      ".*--run-id " + runId + "\" | head -n 1); " +
      "[ -n \"$victim\" ] && kill -9 $victim; wait $rc; echo \"run_case.sh exit $?\"";
  return runCommand(script, 240);
}

// --from-step takes 0 .. 2^32-1: a negative step or one past it is refused naming the option
// (it was taken as "not given" or cut to 32 bits).
TEST(RestartOptions, AFromStepOutOfRangeIsRefusedNamingTheOption) {
  const fs::path dir = freshDir("restart-opt");
  const std::string coupler = std::string(RAILCOSIM_BIN_DIR) + "/coupler_node ";
  for (const std::string step : {"-1", "4294967296", "8589934591"}) {
    const auto r = runCommand(
        coupler + sourceDir() + kCase + " --restart " + dir.string() + " --from-step " + step, 30);
    EXPECT_NE(r.exitCode, 0) << step << ": " << r.output;
    EXPECT_NE(r.output.find("--from-step"), std::string::npos) << step << ": " << r.output;
    EXPECT_EQ(r.output.find("no case.yaml there"), std::string::npos) << step << ": " << r.output;
  }
  fs::remove_all(dir);
}

class RestartRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = new fs::path(freshDir("restart-ref"));
    const auto r = runFresh(*reference_ / "full", 1.0);
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*reference_);
    delete reference_;
  }
  void SetUp() override { dir_ = freshDir("restart"); }
  void TearDown() override { fs::remove_all(dir_); }

  /// The results of `run` are those of the uninterrupted reference run.
  static void expectSameAsReference(const fs::path& run) {
    const fs::path ref = *reference_ / "full";
    EXPECT_EQ(slurp(run / "timeseries.csv"), slurp(ref / "timeseries.csv"));
    EXPECT_EQ(slurp(run / "columns.csv"), slurp(ref / "columns.csv"));
    // iterations.csv: step .. qn_columns (10 columns), then the wall times.
    EXPECT_EQ(leadingColumns(run / "iterations.csv", 10),
              leadingColumns(ref / "iterations.csv", 10));
    // residuals.csv: step .. qn_columns (8 columns), then the wall times.
    EXPECT_EQ(leadingColumns(run / "residuals.csv", 8), leadingColumns(ref / "residuals.csv", 8));
    EXPECT_EQ(runJson(run)["steps_accepted"], 1000);
    EXPECT_EQ(runJson(run)["status"], "finished");
  }

  static fs::path* reference_;
  fs::path dir_;
};

fs::path* RestartRun::reference_ = nullptr;

TEST_F(RestartRun, DynamicsNodeKilledAfterACheckpointThenRestartedGivesTheSameResults) {
  const fs::path out = dir_ / "run";
  const auto killed = runAndKill(out, "dynamics_node");
  ASSERT_NE(killed.output.find("run_case.sh exit 1"), std::string::npos) << killed.output;
  EXPECT_EQ(runJson(out)["status"], "aborted");
  const auto r = restart(out);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectSameAsReference(out);
  const auto restarts = runJson(out)["restarts"];
  ASSERT_EQ(restarts.size(), 1u);
  EXPECT_GE(restarts[0]["from_step"].get<int>(), 199);
}

TEST_F(RestartRun, CouplerKilledAfterACheckpointThenRestartedGivesTheSameResults) {
  const fs::path out = dir_ / "run";
  const auto killed = runAndKill(out, "coupler_node");
  ASSERT_NE(killed.output.find("run_case.sh exit 137"), std::string::npos) << killed.output;
  EXPECT_EQ(runJson(out)["status"], "killed");
  const auto r = restart(out);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectSameAsReference(out);
}

TEST_F(RestartRun, ExtendingAFinishedRunGivesTheRowsOfOneLongerRun) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(runFresh(out, 0.6).exitCode, 0);
  // run.json names every file of the newest complete checkpoint, the nodes' with their host.
  const auto files = runJson(out)["last_checkpoint_files"];
  ASSERT_EQ(files.size(), 3u) << files;
  EXPECT_EQ(files[0]["file"], (out / "checkpoints/coupler/step-000000599.state").string());
  EXPECT_EQ(files[2]["node"], "dynamics");
  EXPECT_EQ(files[2]["file"], (out / "checkpoints/dynamics/step-000000599.state").string());
  EXPECT_FALSE(files[2]["host"].get<std::string>().empty());
  // Nothing left to do without a later end time: refused, the folder unchanged.
  const std::string before = slurp(out / "timeseries.csv");
  const auto same = restart(out);
  EXPECT_EQ(same.exitCode, 2) << same.output;
  EXPECT_NE(same.output.find("extend the run with --set run.t_end_s"), std::string::npos)
      << same.output;
  EXPECT_EQ(slurp(out / "timeseries.csv"), before);
  const auto r = restart(out, "--set run.t_end_s=1.0");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectSameAsReference(out);
  EXPECT_EQ(runJson(out)["restarts"][0]["from_step"], 599);
}

// The flexible (slab) track adds rail and slab coordinates to the dynamics' state vector: they are
// saved with it, and an extended run equals one longer run.
TEST_F(RestartRun, FlexibleTrackStateIsSavedWithTheStateVector) {
  const std::string slab = "--set dynamics.track.model=slab";
  ASSERT_EQ(runFresh(dir_ / "long", 0.4, slab).exitCode, 0);
  const fs::path out = dir_ / "run";
  ASSERT_EQ(runFresh(out, 0.2, slab).exitCode, 0);
  const auto r = restart(out, "--set run.t_end_s=0.4");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(slurp(out / "timeseries.csv"), slurp(dir_ / "long" / "timeseries.csv"));
  EXPECT_EQ(leadingColumns(out / "iterations.csv", 10),
            leadingColumns(dir_ / "long" / "iterations.csv", 10));
  // Larger than the rigid-track state of the same train at the same step (rail and slab
  // coordinates; the paper cases themselves run on the slab track since issue 12).
  const fs::path rigid = dir_ / "rigid";
  ASSERT_EQ(runFresh(rigid, 0.2, "--set dynamics.track.model=rigid").exitCode, 0);
  EXPECT_GT(fs::file_size(out / "checkpoints/dynamics/step-000000199.state"),
            fs::file_size(rigid / "checkpoints/dynamics/step-000000199.state"));
}

TEST_F(RestartRun, ATruncatedCheckpointIsRefusedAndThePreviousCompleteOneUsed) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(runFresh(out, 0.6).exitCode, 0);
  const fs::path newest = out / "checkpoints/coupler/step-000000599.state";
  ASSERT_TRUE(fs::exists(newest));
  fs::resize_file(newest, fs::file_size(newest) / 2);
  const auto r = restart(out, "--set run.t_end_s=1.0");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string log = slurp(out / "logs/coupler.log");
  EXPECT_NE(log.find("refused checkpoint " + newest.string() +
                     ": checksum mismatch: the file is truncated or damaged"),
            std::string::npos)
      << log;
  EXPECT_EQ(runJson(out)["restarts"][0]["from_step"], 499);
  expectSameAsReference(out);
  // --from-step names exactly one checkpoint: a damaged one ends the restart.
  fs::resize_file(out / "checkpoints/coupler/step-000000999.state", 100);
  const auto again = restart(out, "--from-step 999 --set run.t_end_s=1.1");
  EXPECT_EQ(again.exitCode, 2) << again.output;
  EXPECT_NE(again.output.find("step-000000999.state: checksum mismatch"), std::string::npos)
      << again.output;
}

// Results files that lost rows the newest checkpoint counted: a plain --restart refuses that one
// and goes on from the previous; checkpoints after the restored step are deleted with their rows.
TEST_F(RestartRun, ShortResultsRefuseTheNewestCheckpointAndLaterOnesAreDroppedAfterTheCut) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(runFresh(out, 0.6).exitCode, 0);
  ASSERT_TRUE(fs::exists(out / "checkpoints/coupler/step-000000599.state"));
  {
    // Header, initial row and the rows of steps 0..549: short for 599, enough for 499.
    std::istringstream all(slurp(out / "timeseries.csv"));
    std::string line, kept;
    for (int i = 0; i < 552 && std::getline(all, line); ++i) kept += line + '\n';
    std::ofstream cut(out / "timeseries.csv", std::ios::binary | std::ios::trunc);
    cut << kept;
  }
  const auto r = restart(out, "--set run.t_end_s=0.55");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string log = slurp(out / "logs/coupler.log");
  EXPECT_NE(log.find("timeseries.csv has"), std::string::npos) << log;
  EXPECT_NE(log.find("the checkpoint of step 599 recorded"), std::string::npos) << log;
  EXPECT_EQ(runJson(out)["restarts"][0]["from_step"], 499);
  EXPECT_FALSE(fs::exists(out / "checkpoints/coupler/step-000000599.state"));
  EXPECT_TRUE(fs::exists(out / "checkpoints/coupler/step-000000549.state"));
  const auto longer = restart(out, "--set run.t_end_s=1.0");
  ASSERT_EQ(longer.exitCode, 0) << longer.output;
  EXPECT_EQ(runJson(out)["restarts"][1]["from_step"], 549);
  expectSameAsReference(out);
}

TEST_F(RestartRun, ACheckpointOfAnotherCaseAndAChangedCaseAreRefused) {
  const fs::path out = dir_ / "run";
  const fs::path other = dir_ / "other";
  ASSERT_EQ(runFresh(out, 0.6).exitCode, 0);
  ASSERT_EQ(runFresh(other, 0.6, "--set coupling.relaxation=0.4").exitCode, 0);
  // Any change but run.t_end_s: refused, listing the keys, before anything is written.
  const std::string before = slurp(out / "timeseries.csv");
  const auto changed =
      restart(out, "--set run.t_end_s=1.0 --set coupling.relaxation=0.4 --set run.dt_s=0.002");
  EXPECT_EQ(changed.exitCode, 2) << changed.output;
  EXPECT_NE(changed.output.find("coupling.relaxation (0.5 -> 0.4)"), std::string::npos)
      << changed.output;
  EXPECT_NE(changed.output.find("run.dt_s (0.001 -> 0.002)"), std::string::npos) << changed.output;
  EXPECT_EQ(slurp(out / "timeseries.csv"), before);
  // The newest coupler file replaced by the other case's: refused, the previous one used.
  fs::copy_file(other / "checkpoints/coupler/step-000000599.state",
                out / "checkpoints/coupler/step-000000599.state",
                fs::copy_options::overwrite_existing);
  const auto r = restart(out, "--set run.t_end_s=1.0");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(slurp(out / "logs/coupler.log").find("written by a run of another case"),
            std::string::npos);
  EXPECT_EQ(runJson(out)["restarts"][0]["from_step"], 499);
  expectSameAsReference(out);
}

// A checkpoint counts only when every node saved its state: here the dynamics node cannot (its
// --checkpoint-dir cannot be created), so none is complete although the fluid's files exist, the
// run goes on to its end (the fluid pruning its files of the incomplete checkpoints), and a
// restart finds nothing to go on from.
TEST_F(RestartRun, ACheckpointThatANodeCouldNotSaveDoesNotCount) {
  const fs::path out = dir_ / "run";
  const auto r =
      runFresh(out, 0.2, "--dynamics \"dynamics_node --checkpoint-dir /proc/railcosim-none\"");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string log = slurp(out / "logs/coupler.log");
  EXPECT_NE(
      log.find("checkpoint of step 99 not complete (node 'dynamics': checkpoint "
               "/proc/railcosim-none/dynamics/step-000000099.state: cannot create its folder"),
      std::string::npos)
      << log;
  // With none complete the fluid keeps only its newest file (keep_from_step = the step taken).
  EXPECT_FALSE(fs::exists(out / "checkpoints/fluid/step-000000099.state"));
  EXPECT_TRUE(fs::exists(out / "checkpoints/fluid/step-000000199.state"));
  EXPECT_FALSE(fs::exists(out / "checkpoints/coupler"));
  EXPECT_EQ(runJson(out)["status"], "finished");
  EXPECT_FALSE(runJson(out).contains("last_checkpoint_step"));
  const auto again = restart(out, "--set run.t_end_s=0.3");
  EXPECT_EQ(again.exitCode, 2) << again.output;
  EXPECT_NE(again.output.find("no checkpoint in checkpoints/coupler/"), std::string::npos)
      << again.output;
}

// A node's damaged state file (issue 15 item 4): with --from-step the restart ends, exit 2,
// nothing changed; without it run_case.sh goes on from the previous complete checkpoint.
TEST_F(RestartRun, ADamagedNodeStateFileFallsBackToThePreviousCheckpointOrEndsWithFromStep) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(runFresh(out, 0.6).exitCode, 0);
  const fs::path state = out / "checkpoints/dynamics/step-000000599.state";
  ASSERT_TRUE(fs::exists(state));
  {
    std::fstream f(state, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x55');
  }
  const std::string before = slurp(out / "timeseries.csv");
  const std::string caseBefore = slurp(out / "case.yaml");
  const auto r = restart(out, "--from-step 599 --set run.t_end_s=1.0");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_EQ(slurp(out / "case.yaml"), caseBefore);  // not rewritten before the nodes restored
  EXPECT_NE(r.output.find("cannot restart: checkpoint"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("checksum mismatch"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("previous complete checkpoint"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(out / "timeseries.csv"), before);
  // run.json still describes the run; the attempt is added to it.
  EXPECT_EQ(runJson(out)["status"], "finished");
  EXPECT_EQ(runJson(out)["steps_accepted"], 600);
  ASSERT_EQ(runJson(out)["failed_restarts"].size(), 1u);
  EXPECT_NE(runJson(out)["failed_restarts"][0]["error"].get<std::string>().find("cannot restart"),
            std::string::npos);
  // Results files that lost rows the checkpoint counted cannot be continued: refused, unchanged.
  const fs::path iterations = out / "iterations.csv";
  const std::string kept = slurp(iterations);
  fs::resize_file(iterations, 100);
  const auto shortened = restart(out, "--from-step 499 --set run.t_end_s=1.0");
  EXPECT_EQ(shortened.exitCode, 2) << shortened.output;
  EXPECT_NE(shortened.output.find("iterations.csv has 100 bytes, the checkpoint of step 499"),
            std::string::npos)
      << shortened.output;
  EXPECT_EQ(fs::file_size(iterations), 100u);
  EXPECT_EQ(runJson(out)["status"], "finished");
  {
    std::ofstream back(iterations, std::ios::binary | std::ios::trunc);
    back << kept;
  }
  // Without --from-step: the newest checkpoint (599) is refused by the dynamics node, and the
  // run goes on from the previous complete one (499) to the same results as one long run.
  const auto automatic = restart(out, "--set run.t_end_s=1.0");
  ASSERT_EQ(automatic.exitCode, 0) << automatic.output;
  EXPECT_NE(automatic.output.find("restarting from the previous complete checkpoint, step 499"),
            std::string::npos)
      << automatic.output;
  expectSameAsReference(out);
}

}  // namespace
}  // namespace railcosim::testing
