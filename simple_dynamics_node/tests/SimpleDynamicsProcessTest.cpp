// Process-level tests of simple_dynamics_node: --check on good and malformed cases, and the swap
// itself: the paper case (short window) coupled implicitly through run_case.sh with the real
// fluid_node and this node in the dynamics role, to completion, with the results folder checked.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/CsvTable.hpp"
#include "tests/support/ProcessRunner.hpp"

namespace {

namespace fs = std::filesystem;
using railcosim::testing::CsvTable;
using railcosim::testing::runCommand;

const std::string kBin = RAILCOSIM_BIN_DIR;
const std::string kSrc = RAILCOSIM_SOURCE_DIR;

TEST(SimpleDynamicsProcess, CheckAcceptsTheExampleCases) {
  for (const char* c :
       {"/cases/paper/simple_dynamics_coupled.yaml", "/cases/simple_dynamics/conformance.yaml"}) {
    const auto r = runCommand(kBin + "/simple_dynamics_node --check " + kSrc + c, 30);
    EXPECT_EQ(r.exitCode, 0) << r.output;
  }
}

TEST(SimpleDynamicsProcess, CheckRejectsMalformedCasesWithExit2) {
  const std::pair<const char*, const char*> cases[] = {
      {"malformed_negative_mass.yaml", "nodes.simple_dynamics.vehicle.mass_kg"},
      {"malformed_unknown_key.yaml", "nodes.simple_dynamics.track.sead"}};
  for (const auto& [file, key] : cases) {
    const auto r = runCommand(
        kBin + "/simple_dynamics_node --check " + kSrc + "/cases/simple_dynamics/" + file, 30);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << r.output;
  }
}

TEST(SimpleDynamicsProcess, RejectsABadCommandLineWithExit2) {
  const auto r = runCommand(kBin + "/simple_dynamics_node --run-id x --domain 999", 30);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--domain"), std::string::npos) << r.output;
}

/// A temp folder removed at the end of the test, also when an assertion fails.
struct TempDir {
  fs::path path = railcosim::testing::freshDir("simple-dyn-swap");
  ~TempDir() { fs::remove_all(path); }
};

TEST(SimpleDynamicsProcess, RunsThePaperCaseCoupledWithTheRealFluidNode) {
  const TempDir tmp;
  const fs::path& out = tmp.path;
  const int domain = railcosim::testing::randomDomain();
  const auto r =
      runCommand("RAILCOSIM_BIN=" + kBin + " " + kSrc + "/launch_scripts/run_case.sh " + kSrc +
                     "/cases/paper/simple_dynamics_coupled.yaml --quiet --timeout 100"
                     " --dynamics simple_dynamics_node --domain " +
                     std::to_string(domain) + " --output " + (out / "run").string(),
                 120);
  std::ifstream dynLog(out / "run/logs/dynamics.log");
  const std::string dynamics((std::istreambuf_iterator<char>(dynLog)), {});
  ASSERT_EQ(r.exitCode, 0) << r.output << "\ndynamics log:\n" << dynamics;
  std::ifstream in(out / "run/run.json");
  const auto run = nlohmann::json::parse(in);
  EXPECT_EQ(run["status"], "finished");
  const auto t = CsvTable::read((out / "run/timeseries.csv").string());
  ASSERT_EQ(t.rows.size(), 51u);  // initial state + 0.1 s / 0.002 s
  // The coupled loads and the node's answers reach the results: the head car carries its
  // downforce (fz < 0) and moves; the track excites every car body; channels come through.
  const auto fz = t.values("head_fz_n");
  EXPECT_LT(fz.back(), 0.0);
  for (const char* car : {"head", "middle", "tail"}) {
    double moved = 0.0;
    for (double v : t.values(std::string(car) + "_z_m")) moved = std::max(moved, std::abs(v));
    EXPECT_GT(moved, 1e-7) << car;
    EXPECT_LT(moved, 0.05) << car;
    for (double v : t.values(std::string(car) + "_front_az_m_s2")) EXPECT_TRUE(std::isfinite(v));
  }
  for (double x : t.values("middle_x_m")) EXPECT_EQ(x, 0.0);  // longitudinal DOF held
  const auto conv = t.values("converged");
  double converged = 0.0;
  for (std::size_t i = 1; i < conv.size(); ++i) converged += conv[i];
  EXPECT_GE(converged, 0.9 * (conv.size() - 1)) << "steps converged within 20 sub-iterations";
}

}  // namespace
