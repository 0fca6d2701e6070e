// Process-level tests: the coupler and the verification nodes as real processes over DDS
// (run_case.sh), each test on a random DDS domain. The analytic added-mass problem gives the
// references (tests/support/AnalyticOscillator.hpp).
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/config/CaseDocument.hpp"
#include "examples/verification/VerificationConfigReader.hpp"
#include "tests/support/AnalyticOscillator.hpp"
#include "tests/support/CsvTable.hpp"
#include "tests/support/ProcessRunner.hpp"

namespace railcosim::testing {
namespace {

namespace fs = std::filesystem;

class VerificationRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir("proc");
    domain_ = randomDomain();
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string caseFile(const std::string& name) const {
    return sourceDir() + "/cases/verification/" + name;
  }
  /// run_case.sh with this test's domain, output folder `out` under the test folder.
  ProcessResult run(const std::string& caseName, const std::string& out,
                    const std::string& extra = "", int timeout_s = 120) const {
    return runCommand("RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() + " " +
                          caseName + " --quiet --domain " + std::to_string(domain_) + " --output " +
                          (dir_ / out).string() + " " + extra,
                      timeout_s);
  }
  nlohmann::json runJson(const std::string& out) const {
    std::ifstream in(dir_ / out / "run.json");
    return nlohmann::json::parse(in);
  }

  std::array<double, 2> observedOrders(const std::string& caseName, const std::string& label);

  fs::path dir_;
  int domain_ = 0;
};

/// Largest position error of every body and DOF against the monolithic Newmark solution (or the
/// exact one), relative to the peak of that DOF, over rows whose step+1 is a multiple of stride.
double maxError(const CsvTable& t, const verification::VerificationSettings& p, double dt,
                bool exact, int stride = 1) {
  static const char* dofs[6] = {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"};
  double worst = 0.0;
  const auto stepCol = t.column("step");
  for (std::size_t b = 0; b < p.bodies.size(); ++b) {
    for (std::size_t j = 0; j < 6; ++j) {
      const auto col = t.column(p.bodies[b] + "_" + dofs[j]);
      const double m = p.mass[j] + p.addedMass[j], c = p.damping[j] + p.addedDamping[j],
                   k = p.stiffness[j] + p.addedStiffness[j], a = p.forcingAmplitude[j],
                   w = 2.0 * M_PI * p.frequencyOf(b);
      double peak = 0.0, err = 0.0;
      for (const auto& row : t.rows) {
        const int n = static_cast<int>(row[stepCol]) + 1;  // row step s ends at (s + 1) dt
        if (n <= 0 || n % stride != 0) continue;
        const double ref = exact ? AnalyticOscillator{m, c, k, a, w}.position(n * dt)
                                 : MonolithicNewmark{m, c, k, a, w}.positionAfter(n, dt);
        peak = std::max(peak, std::abs(ref));
        err = std::max(err, std::abs(row[col] - ref));
      }
      if (peak > 0.0) worst = std::max(worst, err / peak);
    }
  }
  return worst;
}

verification::VerificationSettings problemOf(const std::string& resultsDir) {
  const auto doc = config::CaseDocument::fromFile(resultsDir + "/case.yaml");
  return verification::readVerificationSettings(doc.text(), "case.yaml");
}

TEST_F(VerificationRun, ImplicitCouplingReproducesTheMonolithicSolution) {
  const auto r = run(caseFile("added_mass_implicit.yaml"), "implicit");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string out = (dir_ / "implicit").string();
  const auto t = CsvTable::read(out + "/timeseries.csv");
  ASSERT_EQ(t.rows.size(), 501u);  // initial state + 500 steps
  EXPECT_LE(maxError(t, problemOf(out), 0.002, false), 1e-6);
  const auto it = CsvTable::read(out + "/iterations.csv");
  for (double c : it.values("converged")) ASSERT_EQ(c, 1.0);
  const auto j = runJson("implicit");
  EXPECT_EQ(j["status"], "finished");
  EXPECT_EQ(j["steps_accepted"], 500);
  for (const char* f : {"case.yaml", "columns.csv", "residuals.csv", "logs/coupler.log",
                        "logs/fluid.log", "logs/dynamics.log"}) {
    EXPECT_TRUE(fs::exists(dir_ / "implicit" / f)) << f;
  }
}

/// Runs a case with dt = 4, 2, 1 ms over 0.6 s and returns the two observed orders of the error
/// against the exact solution at the common times.
std::array<double, 2> VerificationRun::observedOrders(const std::string& caseName,
                                                      const std::string& label) {
  std::vector<double> errors;
  int stride = 1;
  for (const char* dt : {"0.004", "0.002", "0.001"}) {
    const std::string out = std::string("dt") + dt;
    const auto r =
        run(caseFile(caseName), out, std::string("--set run.t_end_s=0.6 --set run.dt_s=") + dt);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    if (r.exitCode != 0) return {0.0, 0.0};
    const auto p = problemOf((dir_ / out).string());
    errors.push_back(maxError(CsvTable::read((dir_ / out / "timeseries.csv").string()), p,
                              std::stod(dt), true, stride));
    stride *= 2;
  }
  const double o1 = std::log2(errors[0] / errors[1]), o2 = std::log2(errors[1] / errors[2]);
  std::cout << label << " (DDS): errors " << errors[0] << " " << errors[1] << " " << errors[2]
            << ", observed orders " << o1 << " " << o2 << "\n";
  return {o1, o2};
}

TEST_F(VerificationRun, ImplicitCouplingConvergesWithSecondOrderOverThreeTimeSteps) {
  const auto o = observedOrders("added_mass_implicit.yaml", "implicit");
  EXPECT_NEAR(o[0], 2.0, 0.15);
  EXPECT_NEAR(o[1], 2.0, 0.15);
}

TEST_F(VerificationRun, ExplicitCouplingConvergesWithFirstOrder) {
  const auto o = observedOrders("added_mass_explicit.yaml", "explicit");
  EXPECT_NEAR(o[0], 1.0, 0.2);
  EXPECT_NEAR(o[1], 1.0, 0.2);
}

TEST_F(VerificationRun, StrongAddedMassConstantDivergesAitkenAndIqnConverge) {
  const auto bad = run(caseFile("added_mass_strong.yaml"), "constant");
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.output.find("diverged"), std::string::npos) << bad.output;
  EXPECT_EQ(runJson("constant")["status"], "aborted");
  // Every step accepted before the abort has its row (the coupler writes a step's row once the
  // next step has been advanced, and on the way out of a failed step): the initial row + one per
  // accepted step, and the iterations rows alike.
  const std::size_t accepted = runJson("constant")["steps_accepted"].get<std::size_t>();
  EXPECT_GT(accepted, 0u);
  EXPECT_EQ(CsvTable::read((dir_ / "constant").string() + "/timeseries.csv").rows.size(),
            accepted + 1);
  EXPECT_EQ(CsvTable::read((dir_ / "constant").string() + "/iterations.csv").rows.size(), accepted);

  const auto aitken = run(caseFile("added_mass_strong.yaml"), "aitken",
                          "--set coupling.acceleration=aitken --set coupling.relaxation=0.3");
  ASSERT_EQ(aitken.exitCode, 0) << aitken.output;
  const auto iqn = run(caseFile("added_mass_strong.yaml"), "iqn",
                       "--set coupling.acceleration=iqn_ils --set coupling.relaxation=0.3");
  ASSERT_EQ(iqn.exitCode, 0) << iqn.output;
  const double ma = runJson("aitken")["mean_iterations"];
  const double mi = runJson("iqn")["mean_iterations"];
  std::cout << "ma/m = 2, mean sub-iterations per step: aitken " << ma << ", iqn_ils " << mi
            << "\n";
  EXPECT_LT(mi, ma);
  for (const char* o : {"aitken", "iqn"}) {
    const std::string out = (dir_ / o).string();
    EXPECT_LE(maxError(CsvTable::read(out + "/timeseries.csv"), problemOf(out), 0.002, false),
              1e-6);
    EXPECT_EQ(runJson(o)["steps_not_converged"], 0);
  }
}

// The coupler notices a node killed hard within its peer timeout (2.5 s), publishes ABORT, gives
// it 0.3 s to arrive and ends (its DDS teardown bounded: docs/protocol.md §5). Measured 3.1-3.3 s
// alone and beside a full CPU load; 5.05 and 5.55 s twice, beside the OpenFOAM restart test under
// ctest -j2 on the 2-core machine (not explained yet: the run's logs were gone). The bound is 8 s.
TEST_F(VerificationRun, KillingANodeEndsTheRunWithinEightSecondsNamingIt) {
  const std::string out = (dir_ / "killed").string();
  const std::string runId = "kill-" + std::to_string(domain_) + "-" + std::to_string(::getpid());
  std::thread runner([&] {
    const auto r = run(caseFile("added_mass_implicit.yaml"), "killed",
                       "--run-id " + runId + " --set run.t_end_s=60", 120);
    std::ofstream(dir_ / "runner.txt") << r.exitCode << "\n" << r.output;
  });
  // Wait for some accepted steps, then kill the fluid node hard.
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t rows = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::ifstream in(out + "/timeseries.csv");
    rows = static_cast<std::size_t>(
        std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
    if (rows > 100) break;
  }
  if (rows <= 100) {
    runCommand("pkill -TERM -f -- \"[r]un-id " + runId + "\"", 10);
    runner.join();
    FAIL() << "the run did not get going within 60 s";
  }
  const auto killedAt = std::chrono::steady_clock::now();
  runCommand("pkill -KILL -f -- \"[r]un-id " + runId + " .*--name fluid\"", 10);
  // The coupler must be gone within 8 s.
  double coupler_s = -1.0;
  while (std::chrono::steady_clock::now() - killedAt < std::chrono::seconds(15)) {
    const auto r = runCommand("pgrep -f -- \"[c]oupler_node.*--run-id " + runId + "\"", 5);
    if (r.exitCode != 0) {
      coupler_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - killedAt).count();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  runner.join();
  std::cout << "coupler ended " << coupler_s << " s after the fluid node was killed\n";
  if (coupler_s > 5.0) {  // slower than usual: show where the time went (log lines are timed)
    std::cout << slurp(fs::path(out) / "logs/coupler.log")
              << slurp(fs::path(out) / "logs/dynamics.log");
  }
  ASSERT_GE(coupler_s, 0.0);
  EXPECT_LE(coupler_s, 8.0);  // the logs are printed above when it took more than 5 s
  std::ifstream res(dir_ / "runner.txt");
  int code = 0;
  res >> code;
  const std::string output((std::istreambuf_iterator<char>(res)), std::istreambuf_iterator<char>());
  EXPECT_NE(code, 0);
  EXPECT_NE(output.find("lost node 'fluid'"), std::string::npos) << output;
  // Everything up to the last accepted step is on disk and readable.
  const auto t = CsvTable::read(out + "/timeseries.csv");
  EXPECT_GE(t.rows.size(), rows - 1);
  const auto it = CsvTable::read(out + "/iterations.csv");
  EXPECT_EQ(it.rows.size() + 1, t.rows.size());
  const auto j = runJson("killed");
  EXPECT_EQ(j["status"], "aborted");
  EXPECT_NE(j["abort_reason"].get<std::string>().find("fluid"), std::string::npos);
}

TEST_F(VerificationRun, TwoRunsAtOnceOnOneDomainStayIndependent) {
  // Different forcing in the two runs: each result must match its own reference.
  std::thread a([&] {
    std::ofstream(dir_ / "a.txt") << run(caseFile("added_mass_implicit.yaml"), "a").exitCode;
  });
  std::thread b([&] {
    std::ofstream(dir_ / "b.txt") << run(caseFile("added_mass_parallel.yaml"), "b",
                                         "--set verification.forcing_frequency_hz=2.0 --set "
                                         "verification.body_frequency_step=0.5")
                                         .exitCode;
  });
  a.join();
  b.join();
  for (const char* o : {"a", "b"}) {
    int code = -1;
    std::ifstream(dir_ / (std::string(o) + ".txt")) >> code;
    ASSERT_EQ(code, 0) << o;
    const std::string out = (dir_ / o).string();
    EXPECT_LE(maxError(CsvTable::read(out + "/timeseries.csv"), problemOf(out), 0.002, false), 1e-6)
        << o;
  }
  EXPECT_NE(runJson("a")["run_id"], runJson("b")["run_id"]);
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST_F(VerificationRun, UdpAndDiscoveryServerRunsGiveTheSameResultsAsSharedMemory) {
  const std::string extra = "--set run.t_end_s=0.2";
  ASSERT_EQ(run(caseFile("added_mass_implicit.yaml"), "shm", extra).exitCode, 0);
  const auto udp = run(caseFile("added_mass_implicit.yaml"), "udp", extra + " --transport udp");
  ASSERT_EQ(udp.exitCode, 0) << udp.output;
  // A Discovery Server of our own on a free port of this host.
  const int port = 20000 + domain_ * 10;
  const std::string server = "127.0.0.1:" + std::to_string(port);
  runCommand("(fast-discovery-server -i 0 -l 127.0.0.1 -p " + std::to_string(port) + " > " +
                 (dir_ / "ds.log").string() + " 2>&1 &)",
             10);
  const auto ds = runCommand("RAILCOSIM_DISCOVERY_SERVER=" + server +
                                 " RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " +
                                 runCase() + " " + caseFile("added_mass_implicit.yaml") +
                                 " --quiet --domain " + std::to_string(domain_) +
                                 " --transport ds --output " + (dir_ / "ds").string() + " " + extra,
                             120);
  runCommand(
      "pkill -f -- \"[f]ast-discovery-server -i 0 -l 127.0.0.1 -p " + std::to_string(port) + "\"",
      10);
  ASSERT_EQ(ds.exitCode, 0) << ds.output;
  const std::string reference = readFile(dir_ / "shm" / "timeseries.csv");
  EXPECT_GT(reference.size(), 1000u);
  EXPECT_EQ(readFile(dir_ / "udp" / "timeseries.csv"), reference);
  EXPECT_EQ(readFile(dir_ / "ds" / "timeseries.csv"), reference);
  EXPECT_EQ(runJson("ds")["transport"], "ds");
}

// The solver nodes answer a sub-iteration on the DDS listener thread by default and on their
// main thread with --answer-on main (docs/decisions.md §9). Both paths run the same handlers in
// the same protocol order, so the results must be byte-identical, also with the two nodes on
// different settings.
TEST_F(VerificationRun, AnsweringOnTheMainThreadGivesTheSameResultsAsOnTheListener) {
  const std::string extra = "--set run.t_end_s=0.2";
  const std::string bin = std::string(RAILCOSIM_BIN_DIR) + "/";
  ASSERT_EQ(run(caseFile("added_mass_implicit.yaml"), "listener", extra).exitCode, 0);
  const auto main =
      run(caseFile("added_mass_implicit.yaml"), "main",
          extra + " --fluid \"" + bin + "verification_fluid_node --answer-on main\"" +
              " --dynamics \"" + bin + "verification_structure_node --answer-on main\"");
  ASSERT_EQ(main.exitCode, 0) << main.output;
  const auto mixed =
      run(caseFile("added_mass_implicit.yaml"), "mixed",
          extra + " --dynamics \"" + bin + "verification_structure_node --answer-on main\"");
  ASSERT_EQ(mixed.exitCode, 0) << mixed.output;
  EXPECT_NE(readFile(dir_ / "main" / "logs" / "fluid.log").find("(main thread answers)"),
            std::string::npos);
  EXPECT_NE(readFile(dir_ / "listener" / "logs" / "fluid.log").find("(listener thread answers)"),
            std::string::npos);
  const std::string reference = readFile(dir_ / "listener" / "timeseries.csv");
  EXPECT_GT(reference.size(), 1000u);
  EXPECT_EQ(readFile(dir_ / "main" / "timeseries.csv"), reference);
  EXPECT_EQ(readFile(dir_ / "mixed" / "timeseries.csv"), reference);
  // Same sub-iterations per step on every path.
  const CsvTable a = CsvTable::read((dir_ / "listener" / "iterations.csv").string());
  const CsvTable b = CsvTable::read((dir_ / "main" / "iterations.csv").string());
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const auto ia = a.column("iterations"), ib = b.column("iterations");
  for (std::size_t r = 0; r < a.rows.size(); ++r) EXPECT_EQ(a.rows[r][ia], b.rows[r][ib]) << r;
}

TEST(SolverNodeOptions, AnUnknownAnswerThreadIsRejectedNamingTheOption) {
  const auto r = runCommand(
      std::string(RAILCOSIM_BIN_DIR) + "/verification_fluid_node --run-id x --answer-on sideways",
      30);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--answer-on 'sideways': allowed listener, main"), std::string::npos)
      << r.output;
}

TEST_F(VerificationRun, MalformedCasesGiveAOneLineErrorNamingTheKey) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(sourceDir() + "/cases/verification/malformed")) {
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    ASSERT_EQ(first.rfind("# expect: ", 0), 0u) << entry.path();
    const std::string expect = first.substr(10);
    const auto r = run(entry.path().string(), entry.path().stem().string(), "", 60);
    EXPECT_EQ(r.exitCode, 2) << entry.path() << "\n" << r.output;
    // The error line names the key; exactly one line says "error".
    std::size_t errorLines = 0;
    std::string errorLine;
    std::istringstream lines(r.output);
    for (std::string l; std::getline(lines, l);) {
      if (l.find("error") != std::string::npos) {
        ++errorLines;
        errorLine = l;
      }
    }
    EXPECT_EQ(errorLines, 1u) << entry.path() << "\n" << r.output;
    EXPECT_NE(errorLine.find(expect), std::string::npos)
        << entry.path() << ": expected '" << expect << "' in: " << errorLine;
    EXPECT_LT(r.wall_s, 30.0) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace railcosim::testing
