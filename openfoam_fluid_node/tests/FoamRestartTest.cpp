// Restart of a run with the OpenFOAM fluid node (docs/restart.md §7): the tiny 2D train case
// (tests/cases/train2d_tiny.yaml, moving overset mesh, implicit IQN-ILS with dynamics_node)
// shortened to 10 steps with a checkpoint every 5. The OpenFOAM solver killed (SIGKILL) after
// the checkpoint of step 4 and the run restarted must end with the timeseries.csv of an
// uninterrupted run byte for byte (iterations.csv and residuals.csv apart from their wall-time
// columns); a truncated file of a checkpoint's time folder is refused with one line, results
// untouched. A restart refused by another node (a damaged dynamics state file) leaves the
// OpenFOAM case as it was: the later checkpoint's time folder stays and coupling.dat of the
// first run is not touched (issue #15).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/ProcessRunner.hpp"
#include "tests/support/ResultsFiles.hpp"

namespace fs = std::filesystem;
using railcosim::testing::freshDir;
using railcosim::testing::leadingColumns;
using railcosim::testing::randomDomain;
using railcosim::testing::runCase;
using railcosim::testing::runCommand;
using railcosim::testing::runJson;
using railcosim::testing::slurp;

namespace {

const std::string kTiny =
    std::string(RAILCOSIM_SOURCE_DIR) + "/openfoam_fluid_node/tests/cases/train2d_tiny.yaml";
const std::string kEnv = "RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " ";

railcosim::testing::ProcessResult restart(const fs::path& dir, const std::string& extra) {
  return runCommand(kEnv + runCase() + " --restart " + dir.string() + " --quiet --domain " +
                        std::to_string(randomDomain()) + " " + extra,
                    200);
}

constexpr const char* kShort = " --set run.t_end_s=0.02 --set coupling.checkpoint.interval_steps=5";

/// The uninterrupted run in `out`: 10 steps of 2 ms, checkpoints at steps 4 and 9 (the last).
railcosim::testing::ProcessResult runReference(const fs::path& out) {
  return runCommand(kEnv + runCase() + " " + kTiny + " --quiet --domain " +
                        std::to_string(randomDomain()) + " --output " + out.string() + kShort,
                    200);
}

/// The same run, its OpenFOAM solver killed with SIGKILL once the checkpoint of step 4 is
/// complete; waits for run_case.sh. The solver is the one process whose environment carries
/// this run's id in RAILCOSIM_NODE_ARGS (openfoam_fluid_node execs it; run.json lists the
/// nodes' pids only at the end).
railcosim::testing::ProcessResult runAndKillTheSolver(const fs::path& out) {
  const std::string runId = "foamkill" + std::to_string(randomDomain());
  const std::string marker = (out / "checkpoints/coupler/step-000000004.state").string();
  return runCommand(kEnv + runCase() + " " + kTiny + " --quiet --domain " +
                        std::to_string(randomDomain()) + " --run-id " + runId + " --output " +
                        out.string() + kShort + " & rc=$!; for i in $(seq 1 3000); do [ -f " +
                        marker +
                        " ] && break; sleep 0.05; done; for p in /proc/[0-9]*; do grep -qa "
                        "\"RAILCOSIM_NODE_ARGS=--run-id " +
                        runId +
                        " \" $p/environ 2>/dev/null && "
                        "kill -9 ${p#/proc/}; done; wait $rc; echo \"run_case.sh exit $?\"",
                    200);
}

// One test, one uninterrupted run for both checks (the OpenFOAM tests' time budget is tight).
TEST(FoamRestart, KilledSolverRestartedIsBitIdenticalAndATruncatedTimeFolderIsRefused) {
  const fs::path dir = freshDir("foamrestart");
  const fs::path ref = dir / "full";
  const auto first = runReference(ref);
  ASSERT_EQ(first.exitCode, 0) << first.output;
  // The checkpoints: the node's state files and OpenFOAM's time folders with their state.
  for (const char* f :
       {"checkpoints/coupler/step-000000004.state", "checkpoints/fluid/step-000000004.state",
        "checkpoints/coupler/step-000000009.state", "openfoam/0.01/uniform/railcosimCheckpoint",
        "openfoam/0.01/polyMesh/points", "openfoam/0.02/uniform/railcosimCheckpoint"}) {
    EXPECT_TRUE(fs::exists(ref / f)) << f;
  }
  EXPECT_EQ(runJson(ref)["last_checkpoint_step"], 9);

  // Killed after the checkpoint of step 4, restarted from it: steps 5..9 computed again.
  const fs::path out = dir / "killed";
  const auto killed = runAndKillTheSolver(out);
  ASSERT_NE(killed.output.find("run_case.sh exit 1"), std::string::npos) << killed.output;
  ASSERT_EQ(runJson(out)["status"], "aborted") << killed.output;
  ASSERT_EQ(runJson(out)["last_checkpoint_step"], 4) << killed.output;
  const auto r = restart(out, "");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(slurp(out / "timeseries.csv"), slurp(ref / "timeseries.csv"));
  EXPECT_EQ(leadingColumns(out / "iterations.csv", 10), leadingColumns(ref / "iterations.csv", 10));
  EXPECT_EQ(leadingColumns(out / "residuals.csv", 8), leadingColumns(ref / "residuals.csv", 8));
  const auto json = runJson(out);
  EXPECT_EQ(json["status"], "finished");
  EXPECT_EQ(json["steps_accepted"], 10);
  ASSERT_EQ(json["restarts"].size(), 1u);
  EXPECT_EQ(json["restarts"][0]["from_step"], 4);
  const std::string log = slurp(out / "logs" / "fluid.log");
  EXPECT_NE(log.find("restart from time folder 0.01"), std::string::npos) << log;
  EXPECT_NE(log.find("restored the checkpoint of step 4 from time folder 0.01"), std::string::npos)
      << log;

  const fs::path cut = dir / "truncated";
  fs::copy(ref, cut, fs::copy_options::recursive);
  const fs::path couplingDat = cut / "openfoam/postProcessing/coupling/coupling.dat";
  const std::string firstRunRows = slurp(couplingDat);
  ASSERT_FALSE(firstRunRows.empty());

  // The dynamics node refuses the restart from step 4 (its state file damaged) after the OpenFOAM
  // solver started from 0.01: the checkpoint of step 9 (time folder 0.02), which the coupler
  // still holds, must stay, and the OpenFOAM results must not change.
  const fs::path dynState = cut / "checkpoints/dynamics/step-000000004.state";
  const std::string dynBytes = slurp(dynState);
  ASSERT_GT(dynBytes.size(), 100u);
  {
    std::string damaged = dynBytes;
    damaged[damaged.size() / 2] = static_cast<char>(damaged[damaged.size() / 2] ^ 0x5a);
    std::ofstream(dynState, std::ios::binary | std::ios::trunc) << damaged;
  }
  const auto otherNode = restart(cut, "--from-step 4");
  EXPECT_EQ(otherNode.exitCode, 2) << otherNode.output;
  const std::string otherLog = slurp(cut / "logs" / "fluid.log");  // it did start from 0.01
  EXPECT_NE(otherLog.find("restored the checkpoint of step 4"), std::string::npos) << otherLog;
  EXPECT_TRUE(fs::exists(cut / "openfoam/0.02/uniform/railcosimCheckpoint"));
  EXPECT_EQ(slurp(couplingDat), firstRunRows);
  std::ofstream(dynState, std::ios::binary | std::ios::trunc) << dynBytes;

  // A checkpoint time folder with a file cut to half: refused with one line, results untouched
  // (the solver then starts from time 0 only to report it: coupling.dat must stay).
  const fs::path p = cut / "openfoam" / "0.01" / "p";
  fs::resize_file(p, fs::file_size(p) / 2);
  const std::string before = slurp(cut / "timeseries.csv");
  const auto refused = restart(cut, "--from-step 4");
  EXPECT_EQ(refused.exitCode, 2) << refused.output;
  EXPECT_NE(refused.output.find("cannot restart: checkpoint"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("0.01 is not the one the checkpoint wrote"), std::string::npos)
      << refused.output;
  EXPECT_EQ(slurp(cut / "timeseries.csv"), before);
  EXPECT_EQ(slurp(couplingDat), firstRunRows);
  EXPECT_TRUE(fs::exists(cut / "openfoam/0.02/uniform/railcosimCheckpoint"));
  const auto cutJson = runJson(cut);
  EXPECT_EQ(cutJson["status"], "finished");
  ASSERT_EQ(cutJson["failed_restarts"].size(), 2u);
  EXPECT_NE(cutJson["failed_restarts"][1]["error"].get<std::string>().find("truncated"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
