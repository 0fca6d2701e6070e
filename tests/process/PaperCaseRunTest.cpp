// Process-level test of the paper's case (cases/paper/) with the three real nodes in every
// coupling mode, over a shortened window (0.3 s, the train still in open air before the portal):
// files, columns, finite values, iterations within the cap, and the sign of the lifts the paper
// reports (head-car downforce, tail-car lift; train_tunnel_fsi_paper.txt §4.1).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/CsvTable.hpp"
#include "tests/support/ProcessRunner.hpp"

namespace railcosim::testing {
namespace {

namespace fs = std::filesystem;

struct ModeCase {
  const char* name;
  const char* caseFile;
  const char* extra;
  bool aerodynamic;
};

class PaperCaseRun : public ::testing::TestWithParam<ModeCase> {
 protected:
  void SetUp() override { dir_ = freshDir("paper"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_P(PaperCaseRun, RunsAndWritesConsistentResults) {
  const ModeCase& m = GetParam();
  const std::string out = (dir_ / m.name).string();
  const auto r = runCommand("RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() +
                                " " + sourceDir() + "/cases/paper/" + m.caseFile +
                                " --quiet --domain " + std::to_string(randomDomain()) +
                                " --output " + out + " --set run.t_end_s=0.3 " + m.extra,
                            240);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* f : {"timeseries.csv", "iterations.csv", "residuals.csv", "columns.csv",
                        "case.yaml", "run.json"}) {
    ASSERT_TRUE(fs::exists(fs::path(out) / f)) << f;
  }
  const auto t = CsvTable::read(out + "/timeseries.csv");
  ASSERT_EQ(t.rows.size(), 301u);  // initial state + 300 steps
  for (const auto& row : t.rows) {
    for (double v : row) ASSERT_TRUE(std::isfinite(v));
  }
  for (const char* car : {"head", "middle", "tail"}) {
    for (const char* c : {"_z_m", "_y_m", "_az_m_s2", "_fz_n"}) t.column(std::string(car) + c);
  }
  std::ifstream in(out + "/run.json");
  const auto run = nlohmann::json::parse(in);
  EXPECT_EQ(run["status"], "finished");
  const auto it = CsvTable::read(out + "/iterations.csv");
  for (double n : it.values("iterations")) EXPECT_LE(n, 20.0);  // coupling.max_iterations

  double headLift = 0.0, tailLift = 0.0;
  for (double v : t.values("head_fz_n")) headLift += v / static_cast<double>(t.rows.size());
  for (double v : t.values("tail_fz_n")) tailLift += v / static_cast<double>(t.rows.size());
  if (m.aerodynamic) {
    EXPECT_LT(headLift, -1000.0) << "head car downforce";
    EXPECT_GT(tailLift, 1000.0) << "tail car lift";
    // The fluid node's channels are in the timeseries too, named apart from the applied loads.
    t.column("fluid.head_fz_n");
    t.column("head_hb_p_pa");
  } else {
    EXPECT_EQ(headLift, 0.0);
    EXPECT_EQ(tailLift, 0.0);
  }
  // The car bodies move (irregularities, loads) but stay within the paper's order (< 30 mm).
  double zmax = 0.0;
  for (const char* col : {"head_z_m", "middle_z_m", "tail_z_m"}) {
    for (double v : t.values(col)) zmax = std::max(zmax, std::abs(v));
  }
  EXPECT_GT(zmax, 1e-6);
  EXPECT_LT(zmax, 0.03);
}

// Issue 12 item 5, with the real nodes: an open-air one-way run (fluid open_air model, steady
// loads) on ideal track starts in the static equilibrium under the initial (step −1) loads and
// stays at rest: max |a_z| of every car body, CG and floor points, over the first 1 s <= 0.01 m/s²
// (measured 1e-11). Before, the tail car started at 0.265 m/s² (its lift on the unloaded
// equilibrium).
TEST(PaperCaseOpenAir, OneWayRunOnIdealTrackStartsAndStaysAtRest) {
  const fs::path dir = freshDir("open_air");
  const std::string out = (dir / "run").string();
  const auto r =
      runCommand("RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() + " " +
                     sourceDir() + "/cases/paper/open_air_coupled.yaml" + " --quiet --domain " +
                     std::to_string(randomDomain()) + " --output " + out +
                     " --set run.t_end_s=1.0 --set coupling.mode=one_way"
                     " --set dynamics.irregularity.source=none",
                 240);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto t = CsvTable::read(out + "/timeseries.csv");
  ASSERT_EQ(t.rows.size(), 1001u);
  double maxAz = 0.0, meanTailLift = 0.0;
  for (const char* car : {"head", "middle", "tail"}) {
    for (const char* c :
         {"_az_m_s2", "_floor_front_az_m_s2", "_floor_mid_az_m_s2", "_floor_rear_az_m_s2"}) {
      const auto v = t.values(std::string(car) + c);
      for (std::size_t i = 1; i < v.size(); ++i) maxAz = std::max(maxAz, std::abs(v[i]));
    }
  }
  for (double v : t.values("tail_fz_n")) meanTailLift += v / static_cast<double>(t.rows.size());
  EXPECT_LT(maxAz, 0.01);
  EXPECT_GT(meanTailLift, 5000.0) << "the loads act (tail-car lift in open air)";
  // Outputs are measured from the loaded start: no jump from the step −1 row, and at rest.
  for (const char* car : {"head", "middle", "tail"}) {
    for (double v : t.values(std::string(car) + "_z_m")) EXPECT_LT(std::abs(v), 1e-6) << car;
  }
  fs::remove_all(dir);
}

// Issue 16: a candidate path against the reference path of the paper's two-way coupled case
// (serial, every step re-advanced after the fluid's second answer, linear predictor: the case's
// setting before the fast path) over the shortened window (0.3 s), column by column, every step
// converged in both runs. Motion columns: within motionTolerance of the column's largest value.
// Load columns (forces and moments, the coupler's and the fluid's channels): within
// loadsTolerance of the largest value of the column, or with loadsBlockScaled of the largest
// value of its block (all forces, or all moments) — the scaling the coupling tolerance itself
// uses (docs/protocol.md §4: W scales every block by its size), in which a side force of a few
// newtons beside lifts of 10 kN is not judged against its own few newtons.
struct Candidate {
  std::string name;
  std::string sets;  ///< the --set options that select it
  double motionTolerance;
  double loadsTolerance;
  bool loadsBlockScaled = false;
};

const std::string kReferenceSets =
    "--set coupling.accept_on_loads=false --set coupling.predictor=linear";

bool endsWith(const std::string& name, const char* end) {
  const std::string e(end);
  return name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
}
bool isForceColumn(const std::string& name) {
  return endsWith(name, "_fx_n") || endsWith(name, "_fy_n") || endsWith(name, "_fz_n");
}
bool isMomentColumn(const std::string& name) {
  return endsWith(name, "_mx_nm") || endsWith(name, "_my_nm") || endsWith(name, "_mz_nm");
}

/// The largest magnitude of column c, or with blockScaled of every column of c's load block.
double columnScale(const CsvTable& t, std::size_t c, bool blockScaled) {
  const std::string& name = t.header[c];
  double scale = 0.0;
  for (std::size_t k = 0; k < t.header.size(); ++k) {
    const bool same = blockScaled ? (isForceColumn(name) && isForceColumn(t.header[k])) ||
                                        (isMomentColumn(name) && isMomentColumn(t.header[k]))
                                  : k == c;
    if (!same) continue;
    for (const auto& row : t.rows) scale = std::max(scale, std::abs(row[k]));
  }
  return scale;
}

void expectCandidateMatchesSerial(const fs::path& dir, const std::string& trackModel,
                                  const Candidate& candidate) {
  auto run = [&](const std::string& name, const std::string& sets) {
    const std::string out = (dir / (trackModel + "_" + name)).string();
    const auto r = runCommand(
        "RAILCOSIM_BIN=" + std::string(RAILCOSIM_BIN_DIR) + " " + runCase() + " " + sourceDir() +
            "/cases/paper/coupled_implicit.yaml --quiet --domain " +
            std::to_string(randomDomain()) + " --output " + out +
            " --set run.t_end_s=0.3 --set dynamics.track.model=" + trackModel + " " + sets,
        240);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    for (double c : CsvTable::read(out + "/iterations.csv").values("converged")) {
      EXPECT_EQ(c, 1.0) << name;
    }
    return CsvTable::read(out + "/timeseries.csv");
  };
  const auto serial = run("reference", kReferenceSets);
  const auto other = run(candidate.name, candidate.sets);
  ASSERT_EQ(serial.header, other.header);
  ASSERT_EQ(serial.rows.size(), 301u);
  ASSERT_EQ(other.rows.size(), serial.rows.size());
  std::size_t compared = 0;
  for (std::size_t c = 0; c < serial.header.size(); ++c) {
    const std::string& name = serial.header[c];
    if (name == "step" || name == "time_s" || name == "iterations" || name == "converged") continue;
    const bool load = isForceColumn(name) || isMomentColumn(name);
    const double scale = columnScale(serial, c, load && candidate.loadsBlockScaled);
    double worst = 0.0;
    for (std::size_t i = 0; i < serial.rows.size(); ++i) {
      worst = std::max(worst, std::abs(other.rows[i][c] - serial.rows[i][c]));
    }
    const double tolerance = load ? candidate.loadsTolerance : candidate.motionTolerance;
    EXPECT_LE(worst, tolerance * std::max(scale, 1e-12))
        << candidate.name << ": " << name << " (scale " << scale << ")";
    ++compared;
  }
  EXPECT_GT(compared, 200u);
}

// The parallel scheme converges to the same fixed point: every column within the case's
// coupling.tolerance (1e-6) of its largest value. Measured: 3e-7 at most (the head car's floor
// lateral accelerations).
const Candidate kParallel{
    "parallel", "--set coupling.scheme=parallel --set coupling.predictor=linear", 1.0e-6, 1.0e-6};

TEST(PaperCaseParallelScheme, MatchesSerialReferenceOnRigidTrack) {
  const fs::path dir = freshDir("parallel_rigid");
  expectCandidateMatchesSerial(dir, "rigid", kParallel);
  fs::remove_all(dir);
}

TEST(PaperCaseParallelScheme, MatchesSerialReferenceOnSlabTrack) {
  const fs::path dir = freshDir("parallel_slab");
  expectCandidateMatchesSerial(dir, "slab", kParallel);
  fs::remove_all(dir);
}

// The case as written (coupling.accept_on_loads with the quadratic predictor, docs/performance.md
// §3): the dynamics keeps its answer to the loads of the predicted motion, which the fluid's
// check finds within the loads tolerance of the fixed point's. Motions within the coupling
// tolerance (1e-6) of their largest value: measured 2.6e-7 (head floor lateral acceleration).
// Loads within 1e-6 of their block (measured 5e-9; against a column's own largest value the worst
// is the head car's roll moment, 1.2e-4 of its 0.13 N·m). With the linear predictor the motions
// differ by 2.2e-6 and the head side force by 8.1e-4 of its own largest value (the predictor's
// error, 2.3e-3, times the side force's sensitivity to the lateral motion): why the case uses the
// quadratic one.
TEST(PaperCaseAcceptOnLoads, MatchesSerialReferenceOnSlabTrack) {
  const fs::path dir = freshDir("accept_on_loads_slab");
  expectCandidateMatchesSerial(dir, "slab", {"as_written", "", 1.0e-6, 1.0e-6, true});
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Modes, PaperCaseRun,
    ::testing::Values(ModeCase{"none", "coupled_none.yaml", "", false},
                      ModeCase{"one_way", "coupled_one_way.yaml", "", true},
                      ModeCase{"explicit", "coupled_implicit.yaml", "--set coupling.mode=explicit",
                               true},
                      ModeCase{"implicit_serial", "coupled_implicit.yaml", "", true},
                      ModeCase{"implicit_parallel", "coupled_implicit_vertical.yaml",
                               "--set coupling.scheme=parallel", true}),
    [](const ::testing::TestParamInfo<ModeCase>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace railcosim::testing
