// Trust without DDS-Security (issue #14, docs/security.md §2): a participant that is not the
// run's coupler cannot steer it, and a second node claiming a taken role is refused. Every test
// runs the analytic added-mass case (cases/verification) on a DDS domain of its own and compares
// the disturbed run's timeseries.csv byte for byte with an undisturbed run of the same case
// (the protocol is lock-step and the nodes deterministic: docs/distributed.md §2).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/ProcessRunner.hpp"

namespace railcosim::testing {
namespace {

namespace fs = std::filesystem;

class TrustRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir("trust");
    domain_ = randomDomain();
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string bin(const std::string& name) const {
    return std::string(RAILCOSIM_BIN_DIR) + "/" + name;
  }
  std::string caseFile() const {
    return sourceDir() + "/cases/verification/added_mass_implicit.yaml";
  }
  /// run_case.sh of the case (t_end_s 1.0: 500 steps) with run id `id` into dir_/out.
  std::string runCaseCommand(const std::string& id, const std::string& out,
                             const std::string& tEnd = "1.0") const {
    return "RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() + " " + caseFile() +
           " --quiet --set run.t_end_s=" + tEnd + " --domain " + std::to_string(domain_) +
           " --run-id " + id + " --output " + (dir_ / out).string();
  }

  fs::path dir_;
  int domain_ = 0;
};

TEST_F(TrustRun, ForgedAbortAndFinishFromAnotherParticipantHaveNoEffect) {
  const auto ref = runCommand(runCaseCommand("trust-ref", "ref", "2.0"), 120);
  ASSERT_EQ(ref.exitCode, 0) << ref.output;

  // The forger starts first (its transient-local history then reaches the nodes before the
  // case does) and goes on through the whole run: ABORT and FINISH for every step number
  // 0..1000 (the coupler's own numbers among them: the run has 1000 steps), and zero
  // loads/kinematics on the applied topics with the same headers.
  const std::string forgeLog = (dir_ / "forge.log").string();
  const auto r = runCommand(
      bin("railcosim_forge") + " --run-id trust-forged --domain " + std::to_string(domain_) +
          " --first-step 0 --last-step 1000 --inputs --bodies 3 --for-s 6 > " + forgeLog +
          " 2>&1 & forger=$!; sleep 0.5; " + runCaseCommand("trust-forged", "forged", "2.0") +
          "; code=$?; wait $forger; exit $code",
      120);
  ASSERT_EQ(r.exitCode, 0) << r.output << slurp(dir_ / "forged/logs/coupler.log");
  const std::string forge = slurp(forgeLog);
  // Both solver nodes' control readers matched the forger: the forged samples did arrive.
  EXPECT_NE(forge.find("control readers matched: 2"), std::string::npos) << forge;
  EXPECT_EQ(slurp(dir_ / "ref/timeseries.csv"), slurp(dir_ / "forged/timeseries.csv"));
  for (const char* node : {"fluid", "dynamics"}) {
    const std::string log = slurp(dir_ / "forged/logs" / (std::string(node) + ".log"));
    EXPECT_TRUE(log.find("ignored railcosim/control from participant") != std::string::npos ||
                log.find("written before the case by participants other than the coupler") !=
                    std::string::npos)
        << node << ":\n"
        << log;
    EXPECT_NE(log.find("finished"), std::string::npos) << log;
  }
}

// The simple dynamics node (written against the protocol and the IDL only) makes the same
// sender check: coupled with the real fluid node on the shortened paper case, a forger's ABORT,
// FINISH and loads change nothing.
TEST_F(TrustRun, SimpleDynamicsNodeObeysOnlyItsCoupler) {
  const std::string simpleCase = sourceDir() + "/cases/paper/simple_dynamics_coupled.yaml";
  const auto command = [&](const std::string& id, const std::string& out) {
    return "RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() + " " + simpleCase +
           " --quiet --set run.t_end_s=0.2 --domain " + std::to_string(domain_) + " --run-id " +
           id + " --output " + (dir_ / out).string();
  };
  const auto ref = runCommand(command("simple-ref", "ref"), 120);
  ASSERT_EQ(ref.exitCode, 0) << ref.output;
  const std::string forgeLog = (dir_ / "forge.log").string();
  const auto r = runCommand(
      bin("railcosim_forge") + " --run-id simple-forged --domain " + std::to_string(domain_) +
          " --first-step 0 --last-step 200 --inputs --bodies 3 --for-s 8 > " + forgeLog +
          " 2>&1 & forger=$!; sleep 0.5; " + command("simple-forged", "forged") +
          "; code=$?; wait $forger; exit $code",
      120);
  ASSERT_EQ(r.exitCode, 0) << r.output << slurp(dir_ / "forged/logs/coupler.log");
  EXPECT_EQ(slurp(dir_ / "ref/timeseries.csv"), slurp(dir_ / "forged/timeseries.csv"));
  const std::string log = slurp(dir_ / "forged/logs/dynamics.log");
  EXPECT_NE(log.find("not the coupler of this run"), std::string::npos) << log;
  EXPECT_NE(log.find("finished"), std::string::npos) << log;
}

TEST_F(TrustRun, SecondDynamicsNodeJoiningMidRunIsRefusedAndNamed) {
  const auto ref = runCommand(runCaseCommand("trust-ref2", "ref", "2.0"), 120);
  ASSERT_EQ(ref.exitCode, 0) << ref.output;

  // A second verification_structure_node with the same run id and even the same name joins
  // once the run has accepted 100 of its 1000 steps; it is started with short timeouts and stopped
  // at the end (it never gets a command it may act on).
  const fs::path out = dir_ / "second";
  const std::string intruderLog = (dir_ / "intruder.log").string();
  const std::string statusLog = (dir_ / "status.log").string();
  // Each stage of the script is logged with its time, so that a run that overruns its limit
  // names the process it waited for.
  const std::string stages = (dir_ / "stages.log").string();
  const auto mark = [&](const std::string& what) {
    return "echo \"$(date +%T.%N) " + what + "\" >> " + stages + "; ";
  };
  const std::string script =
      runCaseCommand("trust-second", "second", "2.0") + " & run=$!; " +
      "for i in $(seq 1 400); do n=$(wc -l < " + (out / "timeseries.csv").string() +
      " 2>/dev/null || echo 0); [ \"$n\" -gt 100 ] && break; sleep 0.02; done; " +
      bin("verification_structure_node") + " --run-id trust-second --domain " +
      std::to_string(domain_) + " --name dynamics --idle-timeout 30 > " + intruderLog +
      " 2>&1 & intruder=$!; " + mark("intruder started") + bin("railcosim-monitor") +
      " --run-id trust-second --domain " + std::to_string(domain_) +
      " --duration 1.5 --timeout 3 echo railcosim/status > " + statusLog + " 2>&1; " +
      mark("monitor ended: $?") + "wait $run; code=$?; " + mark("run_case.sh ended: $code") +
      "kill $intruder 2>/dev/null; wait $intruder; " + mark("intruder ended: $?") + "exit $code";
  const auto r = runCommand(script, 120);
  ASSERT_EQ(r.exitCode, 0) << r.output << "\nstages:\n"
                           << slurp(stages) << "intruder:\n"
                           << slurp(intruderLog) << "coupler:\n"
                           << slurp(out / "logs/coupler.log") << "dynamics:\n"
                           << slurp(out / "logs/dynamics.log") << "fluid:\n"
                           << slurp(out / "logs/fluid.log");
  const std::string coupler = slurp(out / "logs/coupler.log");
  EXPECT_NE(coupler.find("refused node 'dynamics'"), std::string::npos) << coupler;
  EXPECT_NE(coupler.find("the dynamics role is taken by 'dynamics'"), std::string::npos) << coupler;
  // ... and on railcosim/status, as the coupler's own message (read by a monitor meanwhile).
  const std::string status = slurp(statusLog);
  EXPECT_NE(status.find("message: refused node 'dynamics'"), std::string::npos) << status;
  EXPECT_EQ(slurp(dir_ / "ref/timeseries.csv"), slurp(out / "timeseries.csv"));
  const std::string intruder = slurp(intruderLog);
  // It read the case and got ready, but every command of the coupler it received (history of
  // steps long begun) was out of step for it, and it never acted on one.
  EXPECT_NE(intruder.find("ready:"), std::string::npos) << intruder;
  EXPECT_NE(intruder.find("does not fit the protocol"), std::string::npos) << intruder;
}

}  // namespace
}  // namespace railcosim::testing
