// The OpenFOAM fluid node on a generated train case (fluid.model: openfoam): run_case.sh
// generates tests/cases/train2d_tiny.yaml's 2D overset case into the results folder and runs it
// coupled over DDS with dynamics_node (implicit, IQN-ILS); bad keys and unmeshable geometries
// stop at the case check; a fatal solver error ends the run at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/CsvTable.hpp"
#include "tests/support/ProcessRunner.hpp"

namespace fs = std::filesystem;
using railcosim::testing::CsvTable;
using railcosim::testing::freshDir;
using railcosim::testing::randomDomain;
using railcosim::testing::runCase;
using railcosim::testing::runCommand;
using railcosim::testing::slurp;

namespace {

const std::string kSource = RAILCOSIM_SOURCE_DIR;
const std::string kTiny = kSource + "/openfoam_fluid_node/tests/cases/train2d_tiny.yaml";

class FoamTrainCase : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir("foamtrain"); }
  void TearDown() override { fs::remove_all(dir_); }

  /// run_case.sh on the tiny case with extra options; results in DIR/<tag>.
  railcosim::testing::ProcessResult run(const std::string& tag, const std::string& options,
                                        int timeout_s = 200) {
    return runCommand("RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() + " " +
                          kTiny + " --domain " + std::to_string(randomDomain()) + " --output " +
                          (dir_ / tag).string() + " " + options,
                      timeout_s);
  }

  /// The run finished, every step converged, the results folder and the OpenFOAM case in it
  /// are complete, the loads are finite.
  void checkComplete(const std::string& tag, int np) {
    const fs::path results = dir_ / tag;
    for (const char* f : {"run.json", "case.yaml", "timeseries.csv", "iterations.csv",
                          "residuals.csv", "columns.csv", "logs/fluid.log", "logs/coupler.log",
                          "logs/dynamics.log", "openfoam/case.foam", "openfoam/log.blockMesh",
                          "openfoam/log.checkMesh", "openfoam/system/controlDict"}) {
      EXPECT_TRUE(fs::exists(results / f)) << tag << ": " << f;
    }
    // OpenFOAM's time folders for ParaView: write_interval_s 0.02 s, t_end 0.04 s.
    const fs::path times = np > 1 ? results / "openfoam" / "processor0" : results / "openfoam";
    EXPECT_TRUE(fs::exists(times / "0.02" / "p")) << tag;
    EXPECT_TRUE(fs::exists(times / "0.04" / "p")) << tag;
    nlohmann::json json;
    std::ifstream(results / "run.json") >> json;
    EXPECT_EQ(json.at("status"), "finished") << tag;
    EXPECT_EQ(json.at("steps_accepted"), 20) << tag;
    EXPECT_EQ(json.at("steps_not_converged"), 0) << tag;
    const CsvTable ts = CsvTable::read((results / "timeseries.csv").string());
    ASSERT_EQ(ts.rows.size(), 21U) << tag;  // initial state + 20 steps
    for (const char* c :
         {"head_fx_n", "head_fz_n", "head_my_nm", "portal_2m_p_pa", "head_z_m", "head_pitch_rad"}) {
      for (double v : ts.values(c)) EXPECT_TRUE(std::isfinite(v)) << tag << " " << c;
    }
  }

  fs::path dir_;
};

// Coupled with dynamics_node, every sub-iteration run twice from the restored step start
// (fluid.openfoam.verify_redo): the overset mesh moves (nominal path with the start ramp plus
// the applied heave and pitch), and both runs of every pass must give bit-identical loads and
// probe values. Without the overset cell types in the step checkpoint this run stops with a
// floating-point exception in step 3 (measured), so the check can fail.
TEST_F(FoamTrainCase, TinyCaseCoupledWithDynamicsNodeConvergesWithBitIdenticalRedos) {
  const auto r = run("np1", "--set fluid.openfoam.verify_redo=true");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  checkComplete("np1", 1);

  // One redo check per answered pass: as many as the coupler's sub-iterations.
  const CsvTable it = CsvTable::read((dir_ / "np1" / "iterations.csv").string());
  double passes = 0;
  for (double n : it.values("iterations")) passes += n;
  std::ifstream in(dir_ / "np1" / "openfoam" / "postProcessing" / "coupling" / "redoCheck.dat");
  ASSERT_TRUE(in.good());
  int checked = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    int step = 0;
    int iteration = 0;
    int identical = 0;
    double diff = 0;
    ls >> step >> iteration >> identical >> diff;
    EXPECT_EQ(identical, 1) << "step " << step << " iteration " << iteration << ": differs by "
                            << diff;
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(passes));
  EXPECT_GT(passes, 40.0) << "every step must have been iterated (implicit coupling)";

  // The car moved: heave and pitch of the applied kinematics are non-zero (the ramp's pressure
  // load acts on the car) and the mesh followed the nominal path: at t = 0.04 s the ramp
  // (0.02 s) is over and the car's mesh is at its nominal place, 30 m/s * 0.04 s = 1.2 m past
  // its start, nose at x = -1 + 1.2 = 0.2 m (tests/cases/train2d_tiny.yaml).
  const CsvTable ts = CsvTable::read((dir_ / "np1" / "timeseries.csv").string());
  EXPECT_GT(std::abs(ts.values("head_z_m").back()), 1e-9);
  EXPECT_GT(std::abs(ts.values("head_pitch_rad").back()), 1e-9);
  const std::string log = slurp(dir_ / "np1" / "logs" / "fluid.log");
  EXPECT_NE(log.find("openfoam_fluid_node: generated: cells="), std::string::npos);
}

// np 2 against np 1 (hierarchical split in z, both ranks hold both meshes). v1912's
// inverseDistance sizes its hole-cutting voxels from each rank's cell count, so the hole
// boundary differs with the decomposition (1470 against 1456 hole cells here) and the loads
// are not those of the same discrete problem: measured differences 2.4 % of the peak drag, 0.9
// % of the peak lift, 0.4 % of the peak wall pressure. Tolerances 5 % / 5 % / 1 % of the
// peaks: a rank with a stale mesh, lost commands or a wrong reduction of the loads would be
// off by far more (the ramp's loads change by 100 % over the run).
TEST_F(FoamTrainCase, TwoProcessesAgreeWithOneWithinTheHoleCuttingDifference) {
  const auto r1 = run("np1", "");
  ASSERT_EQ(r1.exitCode, 0) << r1.output;
  // Two ranks beside the coupler, the dynamics node and other tests on a 2-core machine: a
  // heartbeat may then pause longer than the default 2.5 s peer timeout.
  const auto r2 = run("np2", "--set fluid.openfoam.processes=2 --set run.timeouts.peer_s=10");
  ASSERT_EQ(r2.exitCode, 0) << r2.output;
  checkComplete("np1", 1);
  checkComplete("np2", 2);
  EXPECT_TRUE(fs::exists(dir_ / "np2" / "openfoam" / "processor1"));
  const CsvTable a = CsvTable::read((dir_ / "np1" / "timeseries.csv").string());
  const CsvTable b = CsvTable::read((dir_ / "np2" / "timeseries.csv").string());
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (const auto& [column, fraction] : std::vector<std::pair<std::string, double>>{
           {"head_fx_n", 0.05}, {"head_fz_n", 0.05}, {"portal_2m_p_pa", 0.01}}) {
    const auto x = a.values(column);
    const auto y = b.values(column);
    double peak = 0;
    for (double v : x) peak = std::max(peak, std::abs(v));
    ASSERT_GT(peak, 0.0) << column;
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_NEAR(y[i], x[i], fraction * peak) << column << " row " << i;
    }
  }
}

// Bad fluid.openfoam values and geometries the generator cannot mesh: the case check (coupler
// --check, run by run_case.sh before any node starts) refuses them with one line naming the key,
// exit code 2; the generator itself says the same.
TEST_F(FoamTrainCase, BadKeysAndUnmeshableGeometriesAreOneLineErrorsWithExit2) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"fluid.openfoam.turbulence=kOmega", "fluid.openfoam.turbulence"},
      {"fluid.openfoam.processes=0", "fluid.openfoam.processes"},
      {"fluid.openfoam.dimension=3", "fluid.openfoam.dimension"},
      {"fluid.openfoam.cell_size_m=-1", "fluid.openfoam.cell_size_m"},
      {"fluid.openfoam.colour=red", "fluid.openfoam.colour"},
      // 0.5 m cannot hold 2 background and 2 car cells of 0.25 m
      {"fluid.openfoam.ground_clearance_m=0.5", "fluid.openfoam.ground_clearance_m"},
      // a 2 m car makes a 4 m section (blockage 0.5): with 1 m clearance and 1 m overset
      // margin its mesh reaches the roof
      {"fluid.openfoam.car_height_m=2", "fluid.openfoam.car_height_m"},
      // the 25.7 m car starting 1 m before the portal does not fit into 10 m of open air
      {"fluid.openfoam.open_air_length_m=10", "fluid.openfoam.open_air_length_m"},
      // probes riding on the cars are not placed yet: refused, not silently missing
      {"'fluid.probes.train=[{name:p,car:0,x_m:1}]'", "fluid.probes.train"},
  };
  for (const auto& [set, key] : cases) {
    const auto r = run("bad", "--set " + set, 30);
    EXPECT_EQ(r.exitCode, 2) << set << ": " << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << set << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << set << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "bad" / "openfoam")) << set;
  }
  const auto g = runCommand(std::string(RAILCOSIM_BIN_DIR) + "/openfoam_generate_case " + kTiny +
                                " --set fluid.openfoam.ground_clearance_m=0.5 --output " +
                                (dir_ / "gen").string(),
                            30);
  EXPECT_EQ(g.exitCode, 2) << g.output;
  EXPECT_NE(g.output.find("fluid.openfoam.ground_clearance_m"), std::string::npos) << g.output;
  EXPECT_NE(g.output.find("unmeshable"), std::string::npos) << g.output;
  EXPECT_EQ(std::count(g.output.begin(), g.output.end(), '\n'), 1) << g.output;
}

// A fatal OpenFOAM error inside a step (here a missing divergence scheme, found at the first
// solve) ends the process through exit(); the node's exit hook tells the coupler at once
// instead of leaving the protocol thread to wait for the step's loads until the case's timeout
// (60 s in couette_coupled): the run must fail within 30 s with the solver's message in the log.
TEST_F(FoamTrainCase, FatalSolverErrorEndsTheRunAtOnce) {
  fs::copy(kSource + "/openfoam_fluid_node/tests/cases/couette_coupled", dir_ / "foam",
           fs::copy_options::recursive);
  const fs::path schemes = dir_ / "foam" / "system" / "fvSchemes";
  std::string text = slurp(schemes);
  const std::string entry = "div(phi,U) Gauss upwind; ";
  ASSERT_NE(text.find(entry), std::string::npos);
  text.erase(text.find(entry), entry.size());
  std::ofstream(schemes) << text;
  const auto r = runCommand(
      "RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() + " " + kSource +
          "/openfoam_fluid_node/tests/data/couette_coupled.yaml --fluid "
          "\"openfoam_fluid_node --foam-case " +
          (dir_ / "foam").string() + "\" --domain " + std::to_string(randomDomain()) +
          " --output " + (dir_ / "results").string(),
      120);
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_LT(r.wall_s, 30.0) << r.output;
  const std::string log = slurp(dir_ / "results" / "logs" / "fluid.log");
  EXPECT_NE(log.find("div(phi,U)"), std::string::npos) << log;
  nlohmann::json json;
  std::ifstream(dir_ / "results" / "run.json") >> json;
  EXPECT_NE(json.at("status"), "finished");
  EXPECT_NE(json.dump().find("solver ended within the step"), std::string::npos) << json.dump();
}

}  // namespace
