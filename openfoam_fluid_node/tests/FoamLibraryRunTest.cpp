// The railcosim OpenFOAM library (librailcosimFoam.so) loads into a real solver run
// (rhoPimpleFoam, Debian 12's OpenFOAM v1912) and its per-car loads match analytic values.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "tests/support/ProcessRunner.hpp"

namespace fs = std::filesystem;
using railcosim::testing::freshDir;
using railcosim::testing::runCommand;

namespace {

struct Load {
  double time_s = 0.0;
  double f[3] = {0, 0, 0};  ///< [N], mesh frame
  double m[3] = {0, 0, 0};  ///< [N m], about the car's centre of gravity
};

class FoamLibraryRun : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir("foamlib"); }
  void TearDown() override { fs::remove_all(dir_); }

  /// Copies a test case of openfoam_fluid_node/tests/cases into the test's folder.
  void copyCase(const std::string& caseName) {
    fs::copy(std::string(RAILCOSIM_SOURCE_DIR) + "/openfoam_fluid_node/tests/cases/" + caseName,
             dir_, fs::copy_options::recursive);
  }

  /// Copies a test case, meshes it and runs its solver.
  railcosim::testing::ProcessResult run(const std::string& caseName) {
    copyCase(caseName);
    return solve();
  }

  /// Meshes the case in the test's folder and runs its solver.
  railcosim::testing::ProcessResult solve() {
    const std::string cmd = "cd " + dir_.string() +
                            " && source " RAILCOSIM_SOURCE_DIR
                            "/openfoam_fluid_node/scripts/foam_env.sh run"
                            " && export LD_LIBRARY_PATH=" RAILCOSIM_FOAM_LIBDIR
                            ":$LD_LIBRARY_PATH"
                            " && blockMesh > log.blockMesh 2>&1"
                            " && rhoPimpleFoam > log.solver 2>&1";
    return runCommand(cmd, 100);
  }

  std::string log() const {
    std::ifstream in(dir_ / "log.solver");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  /// Last record of every car in postProcessing/carLoads/loads.dat.
  std::map<std::string, Load> lastLoads() const {
    std::ifstream in(dir_ / "postProcessing" / "carLoads" / "loads.dat");
    EXPECT_TRUE(in.good()) << "no loads.dat: the function object did not run";
    std::map<std::string, Load> out;
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      Load l;
      std::string car;
      ls >> l.time_s >> car >> l.f[0] >> l.f[1] >> l.f[2] >> l.m[0] >> l.m[1] >> l.m[2];
      EXPECT_FALSE(ls.fail()) << "malformed line: " << line;
      out[car] = l;
    }
    return out;
  }

  fs::path dir_;
};

// A closed box at rest with p = 1e5 Pa everywhere: the load on a plane wall of area A is p*A
// along its outward normal, acting at the centroid (hydrostatics, e.g. White, Fluid Mechanics,
// 7th ed., §2.8), so the moment about a point c is (centroid - c) x F.
TEST_F(FoamLibraryRun, UniformPressureLoadsAreP_timesA_withMomentAboutTheCentreOfGravity) {
  const auto r = run("uniform_box");
  ASSERT_EQ(r.exitCode, 0) << r.output << log();
  const auto loads = lastLoads();
  ASSERT_EQ(loads.size(), 2U);
  const Load& floor = loads.at("floorCar");  // z = 0, 2 m x 1 m, centroid (1, 0.5, 0)
  const Load& front = loads.at("frontCar");  // x = 2, 1 m x 1 m, centroid (2, 0.5, 0.5)
  EXPECT_NEAR(floor.time_s, 0.003, 1e-12);
  // The pressure stays uniform to the p-solver tolerance (1e-12): 1e-6 relative is generous.
  const double tol = 1e-6 * 2e5;
  EXPECT_NEAR(floor.f[0], 0.0, tol);
  EXPECT_NEAR(floor.f[1], 0.0, tol);
  EXPECT_NEAR(floor.f[2], -2e5, tol);
  // CG (0.5, 0.5, 1): (0.5, 0, -1) x (0, 0, -2e5) = (0, 1e5, 0).
  EXPECT_NEAR(floor.m[0], 0.0, tol);
  EXPECT_NEAR(floor.m[1], 1e5, tol);
  EXPECT_NEAR(floor.m[2], 0.0, tol);
  EXPECT_NEAR(front.f[0], 1e5, tol);
  EXPECT_NEAR(front.f[1], 0.0, tol);
  EXPECT_NEAR(front.f[2], 0.0, tol);
  // CG (1, 0, 0): (1, 0.5, 0.5) x (1e5, 0, 0) = (0, 5e4, -5e4).
  EXPECT_NEAR(front.m[0], 0.0, tol);
  EXPECT_NEAR(front.m[1], 5e4, tol);
  EXPECT_NEAR(front.m[2], -5e4, tol);
}

// Plane Couette flow (lid at z = h = 1 m moving at U = 1 m/s, mu = 0.5 Pa s): the steady wall
// shear stress is tau = mu U / h = 0.5 Pa on both walls (White, Viscous Fluid Flow, 3rd ed.,
// §3-2.1), so the viscous part of the loads is +0.5 N on the floor and -0.5 N on the lid (1 m^2).
// After 8 s (about 7 diffusion times h^2 rho / mu) the profile is steady to better than 1e-6.
TEST_F(FoamLibraryRun, CouetteWallShearIsMuU_overH) {
  const auto r = run("couette");
  ASSERT_EQ(r.exitCode, 0) << r.output << log();
  const auto loads = lastLoads();
  ASSERT_EQ(loads.size(), 2U);
  const Load& floor = loads.at("floor");
  const Load& lid = loads.at("lid");
  EXPECT_NEAR(floor.time_s, 8.0, 1e-9);
  EXPECT_NEAR(floor.f[0], 0.5, 1e-6);
  EXPECT_NEAR(lid.f[0], -0.5, 1e-6);
  // Pressure part along z: equal and opposite on the two walls (p uniform across the gap).
  EXPECT_NEAR(floor.f[2], -lid.f[2], 1e-6);
  // Both walls 0.5 m from the CG (0.5, 0.5, 0.5): My = -0.5 m * 0.5 N and +0.5 m * (-0.5 N).
  EXPECT_NEAR(floor.m[1], -0.25, 1e-6);
  EXPECT_NEAR(lid.m[1], -0.25, 1e-6);
}

// A car whose patches match nothing would silently give zero loads: the solver must stop.
TEST_F(FoamLibraryRun, CarWithUnknownPatchStopsTheSolverNamingIt) {
  copyCase("uniform_box");
  // One car names a patch the mesh does not have.
  const fs::path controlDict = dir_ / "system" / "controlDict";
  std::string text;
  {
    std::ifstream in(controlDict);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const std::string from = "patches (front);";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "patches (noSuchPatch);");
  std::ofstream(controlDict) << text;
  const auto r = solve();
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(log().find("car frontCar: 'patches' 1(noSuchPatch) match no patch of the mesh"),
            std::string::npos)
      << log();
}

}  // namespace
