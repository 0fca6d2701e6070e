// The OpenFOAM fluid node in a coupled run over DDS (run_case.sh, coupler_node, the analytic
// structure node of docs/verification.md): 20 implicit IQN-ILS steps of a plane Couette
// start-up in rhoPimpleFoam with the railcosimCoupling function object.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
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

namespace {

const std::string kSource = RAILCOSIM_SOURCE_DIR;

/// One answer of the function object: postProcessing/coupling/coupling.dat.
struct Answer {
  int step = 0;
  int iteration = 0;
  double time_s = 0.0;
  std::string car;
  std::vector<double> loads;  ///< Fx Fy Fz Mx My Mz as written (17 digits)
  std::string text;           ///< the six values as text, for bit-identity
  std::string input;          ///< the car's applied displacement as text (x y z roll pitch yaw)
};

std::vector<Answer> readAnswers(const fs::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << "no " << file;
  std::vector<Answer> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Answer a;
    ls >> a.step >> a.iteration >> a.time_s >> a.car;
    for (int j = 0; j < 6; ++j) {
      std::string v;
      ls >> v;
      a.text += v + " ";
      a.loads.push_back(std::stod(v));
    }
    for (int j = 0; j < 6; ++j) {
      std::string v;
      ls >> v;
      a.input += v + " ";
    }
    EXPECT_FALSE(ls.fail()) << line;
    out.push_back(a);
  }
  return out;
}

/// Wall shear stress on the floor (z = 0) and lid (z = h, moving at U from t = 0) of plane
/// Couette start-up: u = U z/h - (2U/pi) sum_n (1/n) e^{-lambda_n t} sin(n pi (1 - z/h))...,
/// giving tau_floor = (mu U/h) [1 + 2 sum (-1)^n g_n], tau_lid = (mu U/h) [1 + 2 sum g_n], with
/// g_n = e^{-lambda_n t}, lambda_n = n^2 pi^2 nu / h^2 (separation of variables; e.g. White,
/// Viscous Fluid Flow, 3rd ed., §3-3). The solver's implicit Euler steps damp mode n by
/// 1/(1 + lambda_n dt) per step, so g_n = (1 + lambda_n dt)^-N is used: the time error of the
/// scheme is then part of the reference and what remains is the spatial error (20 cells).
void couetteStartupShear(double mu, double rho, double h, double U, double dt, int nSteps,
                         double& floor, double& lid) {
  const double nu = mu / rho;
  double sumAlt = 0.0;
  double sum = 0.0;
  for (int n = 1; n < 400; ++n) {
    const double lambda = n * n * M_PI * M_PI * nu / (h * h);
    const double g = std::pow(1.0 + lambda * dt, -nSteps);
    sumAlt += (n % 2 == 0 ? 1.0 : -1.0) * g;
    sum += g;
  }
  floor = mu * U / h * (1.0 + 2.0 * sumAlt);
  lid = mu * U / h * (1.0 + 2.0 * sum);
}

class FoamCoupledRun : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir("foamcoupled"); }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs tests/data/<caseName>.yaml with tests/cases/<caseName> copied to DIR/<tag>/foam on np
  /// processes; results in DIR/<tag>/results.
  railcosim::testing::ProcessResult runCoupled(const std::string& tag, int np,
                                               const std::string& caseName = "couette_coupled") {
    fs::create_directories(dir_ / tag);
    fs::copy(kSource + "/openfoam_fluid_node/tests/cases/" + caseName, dir_ / tag / "foam",
             fs::copy_options::recursive);
    const std::string cmd = "RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() +
                            " " + kSource + "/openfoam_fluid_node/tests/data/" + caseName +
                            ".yaml --fluid \"openfoam_fluid_node --np " + std::to_string(np) +
                            " --foam-case " + (dir_ / tag / "foam").string() + "\" --domain " +
                            std::to_string(randomDomain()) + " --output " +
                            (dir_ / tag / "results").string();
    return runCommand(cmd, 150);
  }

  /// Every answer of a step identical (bit for bit); returns how many steps were redone.
  int checkRedosIdentical(const std::string& tag) {
    const auto answers =
        readAnswers(dir_ / tag / "foam" / "postProcessing" / "coupling" / "coupling.dat");
    std::map<std::pair<int, std::string>, std::set<std::string>> perStep;
    std::map<std::pair<int, std::string>, int> count;
    for (const auto& a : answers) {
      perStep[{a.step, a.car}].insert(a.text);
      ++count[{a.step, a.car}];
    }
    EXPECT_EQ(perStep.size(), 40U);
    int redone = 0;
    for (const auto& [key, texts] : perStep) {
      EXPECT_EQ(texts.size(), 1U) << tag << " step " << key.first << " " << key.second
                                  << ": a redo gave other loads";
      if (count[key] > 1) ++redone;
    }
    return redone;
  }

  fs::path dir_;
};

TEST_F(FoamCoupledRun, CouetteStartupConvergesWithBitIdenticalRedosAndAnalyticLoads) {
  const auto r = runCoupled("np1", 1);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const fs::path results = dir_ / "np1" / "results";

  // Results folder complete, every step converged.
  for (const char* f : {"run.json", "case.yaml", "timeseries.csv", "iterations.csv",
                        "residuals.csv", "columns.csv", "logs/fluid.log", "logs/coupler.log"}) {
    EXPECT_TRUE(fs::exists(results / f)) << f;
  }
  nlohmann::json run;
  std::ifstream(results / "run.json") >> run;
  EXPECT_EQ(run.at("status"), "finished");
  EXPECT_EQ(run.at("steps_accepted"), 20);
  EXPECT_EQ(run.at("steps_not_converged"), 0);
  const CsvTable ts = CsvTable::read((results / "timeseries.csv").string());
  ASSERT_EQ(ts.rows.size(), 21U);  // initial state + 20 steps
  for (const char* c : {"floor_fx_n", "floor_fz_n", "floor_my_nm", "lid_fx_n", "lid_my_nm"}) {
    for (double v : ts.values(c)) EXPECT_TRUE(std::isfinite(v)) << c;
  }

  // Channels as fluid_node's: per-car loads of the accepted state (the coupler prefixes the
  // names that clash with its own load columns with "fluid.") and the probe pressures, gauge
  // against pRef = 1e5 Pa. No gravity and almost no flow across the gap: p is uniform in z up
  // to the weak thermal transient of the start-up (measured at most 5.4e-6 Pa, in the first
  // steps), so the mid-gap probe equals (p - pRef) on the floor = -Fz_floor / 1 m^2 within
  // 2e-5 Pa.
  {
    const auto chFx = ts.values("fluid.floor_fx_n");
    const auto fx = ts.values("floor_fx_n");
    const auto mid = ts.values("mid_p_pa");
    const auto fz = ts.values("floor_fz_n");
    for (std::size_t i = 0; i < fx.size(); ++i) {
      EXPECT_EQ(chFx[i], fx[i]) << "row " << i;
      EXPECT_NEAR(mid[i], -fz[i], 2e-5) << "row " << i;
    }
    // The gauge pressure has moved: rhoPimpleFoam's energy equation has no viscous-heating
    // term, so the kinetic energy the lid puts in (0.5 rho u^2, about 0.19 J/m^3 at 1 s) is
    // taken from the sensible enthalpy, and p drops by about (gamma - 1) of it (0.075 Pa).
    EXPECT_NEAR(mid.back(), -0.075, 0.01);
  }

  // Redo: every sub-iteration of a step restarts from the step's saved state; the kinematics do
  // not act on this flow (no car motion), so every answer of a step must be bit-identical.
  EXPECT_EQ(checkRedosIdentical("np1"), 40)
      << "every step must have been redone at least once (min_iterations 2)";

  // The accepted loads at t = 1 s against the start-up series (mu = 0.5 Pa s, h = 1 m,
  // U = 1 m/s, rho = p/(R T) with p = 1e5 Pa, T = 300 K, R = 8314.47/28.96 J/(kg K)).
  // Tolerance 0.2 %: the spatial error of 20 cells (mode 1 decay rate off by (pi/40)^2/12,
  // about 5e-4) on the transient part; measured 0.03 %.
  double floorTau = 0;
  double lidTau = 0;
  const double rho = 1e5 / (8314.47 / 28.96 * 300.0);
  couetteStartupShear(0.5, rho, 1.0, 1.0, 0.05, 20, floorTau, lidTau);
  const double floorFx = ts.values("floor_fx_n").back();
  const double lidFx = ts.values("lid_fx_n").back();
  EXPECT_NEAR(floorFx, floorTau, 2e-3 * floorTau);
  EXPECT_NEAR(lidFx, -lidTau, 2e-3 * lidTau);
  // Moments about the CG half-way between the walls: My = -0.5 m * Fx_floor + 0.5 m * Fx_lid.
  EXPECT_NEAR(ts.values("floor_my_nm").back(), -0.5 * floorFx, 1e-9);
  EXPECT_NEAR(ts.values("lid_my_nm").back(), 0.5 * lidFx, 1e-9);
}

// The same run on 2 MPI processes (hierarchical decomposition in z, rank 0 on DDS). The
// decomposed linear systems are the same equations summed in another order, and every solver
// stops at a normalised residual of 1e-12, so the loads may differ by round-off amplified by
// the solver tolerance only: 1e-8 relative on the viscous Fx (measured 3e-11) and 1e-5 N on
// the pressure part Fz, which is (p - pRef) A with p = 1e5 Pa, i.e. 1e-10 of p A (measured
// 1.2e-7 N). Redos stay bit-identical on every rank count.
TEST_F(FoamCoupledRun, TwoProcessesAgreeWithOneWithinSolverTolerance) {
  const auto r1 = runCoupled("np1", 1);
  ASSERT_EQ(r1.exitCode, 0) << r1.output;
  const auto r2 = runCoupled("np2", 2);
  ASSERT_EQ(r2.exitCode, 0) << r2.output;
  EXPECT_TRUE(fs::exists(dir_ / "np2" / "foam" / "processor1"));
  EXPECT_EQ(checkRedosIdentical("np2"), 40);
  const CsvTable a = CsvTable::read((dir_ / "np1" / "results" / "timeseries.csv").string());
  const CsvTable b = CsvTable::read((dir_ / "np2" / "results" / "timeseries.csv").string());
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (const char* c : {"floor_fx_n", "lid_fx_n"}) {
    const auto x = a.values(c);
    const auto y = b.values(c);
    for (std::size_t i = 1; i < x.size(); ++i) EXPECT_NEAR(y[i], x[i], 1e-8 * std::abs(x[i])) << c;
  }
  for (const char* c : {"floor_fz_n", "lid_fz_n"}) {
    const auto x = a.values(c);
    const auto y = b.values(c);
    for (std::size_t i = 1; i < x.size(); ++i) EXPECT_NEAR(y[i], x[i], 1e-5) << c;
  }
}

// Car motion: the whole mesh of tests/cases/couette_moving is "car" 0 (railcosimCar motion
// function): nominal path 0.2 m/s along x plus the applied displacement, which the nearly
// rigid structure keeps below 1e-12 m. x is the periodic, homogeneous direction of the flow, so
// moving the mesh along it must not change the flow: the loads must equal those of the static
// mesh up to round-off (the ALE fluxes cancel; tolerance 1e-8 relative on Fx, measured 5e-11,
// and 1e-5 N on Fz as for np 2). This does not prove the mesh-state restore of a redo: with
// motion along the homogeneous direction a wrong old-point or old-volume state would not show
// (a test with motion normal to the walls is not done, docs/openfoam.md).
TEST_F(FoamCoupledRun, MovingMeshFollowsThePathAndLeavesTheHomogeneousFlowUnchanged) {
  const auto r0 = runCoupled("static", 1);
  ASSERT_EQ(r0.exitCode, 0) << r0.output;
  const auto r1 = runCoupled("moving", 1, "couette_moving");
  ASSERT_EQ(r1.exitCode, 0) << r1.output;

  // The mesh written at t = 0.5 s is shifted by 0.2 m/s * 0.5 s = 0.1 m in x.
  std::ifstream pts(dir_ / "moving" / "foam" / "0.5" / "polyMesh" / "points");
  ASSERT_TRUE(pts.good()) << "no 0.5/polyMesh/points: the mesh did not move";
  std::string text((std::istreambuf_iterator<char>(pts)), std::istreambuf_iterator<char>());
  const auto open = text.find("\n(", text.find("FoamFile"));
  ASSERT_NE(open, std::string::npos);
  double xMin = 1e30;
  double xMax = -1e30;
  for (std::size_t at = text.find('(', open + 2); at != std::string::npos;
       at = text.find('(', at + 1)) {
    const double x = std::stod(text.substr(at + 1));
    xMin = std::min(xMin, x);
    xMax = std::max(xMax, x);
  }
  EXPECT_NEAR(xMin, 0.1, 1e-9);
  EXPECT_NEAR(xMax, 1.1, 1e-9);

  const CsvTable a = CsvTable::read((dir_ / "static" / "results" / "timeseries.csv").string());
  const CsvTable b = CsvTable::read((dir_ / "moving" / "results" / "timeseries.csv").string());
  ASSERT_EQ(a.rows.size(), 21U);
  ASSERT_EQ(b.rows.size(), 21U);
  for (const char* c : {"floor_fx_n", "lid_fx_n"}) {
    const auto x = a.values(c);
    const auto y = b.values(c);
    for (std::size_t i = 1; i < x.size(); ++i) EXPECT_NEAR(y[i], x[i], 1e-8 * std::abs(x[i])) << c;
  }
  for (const char* c : {"floor_fz_n", "lid_fz_n"}) {
    const auto x = a.values(c);
    const auto y = b.values(c);
    for (std::size_t i = 1; i < x.size(); ++i) EXPECT_NEAR(y[i], x[i], 1e-5) << c;
  }

  // Every answer carries its applied displacement (the car's input), below 1e-12 m here.
  const auto answers =
      readAnswers(dir_ / "moving" / "foam" / "postProcessing" / "coupling" / "coupling.dat");
  ASSERT_FALSE(answers.empty());
  for (const auto& x : answers) {
    std::istringstream in(x.input);
    for (double v; in >> v;) EXPECT_LT(std::abs(v), 1e-9) << x.input;
  }
}

TEST(FoamNodeCommand, MissingFoamCaseIsAOneLineErrorWithExit2) {
  const auto r = runCommand(std::string(RAILCOSIM_BIN_DIR) + "/openfoam_fluid_node --run-id x", 20);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("--foam-case DIR is required"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(FoamNodeCommand, BadProcessCountIsAOneLineErrorWithExit2) {
  for (const std::string np : {"0", "two", "-1"}) {
    const auto r = runCommand(std::string(RAILCOSIM_BIN_DIR) + "/openfoam_fluid_node --np " + np +
                                  " --foam-case . --run-id x",
                              20);
    EXPECT_EQ(r.exitCode, 2) << np;
    EXPECT_NE(r.output.find("--np needs a process count 1..9999, not"), std::string::npos)
        << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

TEST(FoamNodeCommand, BadNodeOptionEndsTheSolverWithExit2NamingIt) {
  const fs::path dir = freshDir("foambadopt");
  fs::copy(kSource + "/openfoam_fluid_node/tests/cases/couette_coupled", dir,
           fs::copy_options::recursive);
  const auto r = runCommand(std::string(RAILCOSIM_BIN_DIR) + "/openfoam_fluid_node --foam-case " +
                                dir.string() + " --run-id x --domain 999",
                            60);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  // The solver's banner comes first; the error is one line of its own.
  const auto at = r.output.find("openfoam_fluid_node: error: ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string line = r.output.substr(at, r.output.find('\n', at) - at);
  EXPECT_NE(line.find("--domain"), std::string::npos) << line;
  fs::remove_all(dir);
}

}  // namespace
