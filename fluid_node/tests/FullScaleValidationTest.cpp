// tunnel1d against full-scale wall-pressure measurements (issue 18; docs/fluid.md §7).
// Measurements, digitised (tests/data/validation/*.csv, sources and uncertainty in their headers):
// Gawthorpe & Pope 1976 (Paper C3, 2nd ISAVVT, BHRA), Figs. 3 and 4, Patchway Old tunnel (1140 m,
// no shafts); Fox & Higton 1979 (Paper D1, 3rd ISAVVT, BHRA), Fig. 5, Stanton tunnel (1218 m,
// three airshafts).
// Every case parameter comes from the papers or is a named estimate (cases/validation/*.yaml);
// nothing is fitted to these curves. Metrics as bench/validation/run_validation.py: both curves
// sampled every 10 ms over [0, t_end]; first front = maximum within 0.35 s after the acoustic
// arrival x/c of the entry wave; peak and minimum over the window; rms of the difference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/config/CaseDocument.hpp"
#include "fluid_node/app/StandaloneRunner.hpp"
#include "fluid_node/config/FluidCaseReader.hpp"

namespace railcosim::fluid::app {
namespace {

const std::string kSource = RAILCOSIM_SOURCE_DIR;

struct Series {
  std::vector<double> t, p;
};

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

Series readColumn(const std::string& path, const std::string& column) {
  const auto rows = readCsv(path);
  const auto& head = rows.at(0);
  const auto col =
      static_cast<std::size_t>(std::find(head.begin(), head.end(), column) - head.begin());
  if (col == head.size()) throw std::runtime_error(path + ": no column " + column);
  std::vector<std::pair<double, double>> pts;
  for (std::size_t r = 1; r < rows.size(); ++r)
    pts.emplace_back(std::stod(rows[r][0]), std::stod(rows[r].at(col)));
  std::sort(pts.begin(), pts.end());  // digitised steep fronts are not always in time order
  Series s;
  for (const auto& [t, p] : pts) {
    s.t.push_back(t);
    s.p.push_back(p);
  }
  return s;
}

double interpolate(const Series& s, double t) {
  if (t <= s.t.front()) return s.p.front();
  if (t >= s.t.back()) return s.p.back();
  const auto hi =
      static_cast<std::size_t>(std::upper_bound(s.t.begin(), s.t.end(), t) - s.t.begin());
  const std::size_t lo = hi - 1;
  const double dt = s.t[hi] - s.t[lo];
  const double w = dt > 0.0 ? (t - s.t[lo]) / dt : 0.0;
  return (1.0 - w) * s.p[lo] + w * s.p[hi];
}

struct Metrics {
  double rms = 0.0;
  double frontModel = 0.0, frontMeasured = 0.0;
  double peakModel = -1e300, peakMeasured = -1e300;
  double minModel = 1e300, minMeasured = 1e300;
};

Metrics compare(const Series& model, const Series& measured, double x_m, double tEnd) {
  constexpr double kGrid = 0.01;
  constexpr double kFrontWindow = 0.35;
  const double c = std::sqrt(1.4 * 287.05 * 288.15);  // ISA, as in the cases
  Metrics m;
  m.frontModel = m.frontMeasured = -1e300;
  const auto n = static_cast<std::size_t>(std::lround(tEnd / kGrid));
  double sum = 0.0;
  for (std::size_t i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) * kGrid;
    const double a = interpolate(model, t);
    const double b = interpolate(measured, t);
    sum += (a - b) * (a - b);
    m.peakModel = std::max(m.peakModel, a);
    m.peakMeasured = std::max(m.peakMeasured, b);
    m.minModel = std::min(m.minModel, a);
    m.minMeasured = std::min(m.minMeasured, b);
    if (t <= x_m / c + kFrontWindow) {
      m.frontModel = std::max(m.frontModel, a);
      m.frontMeasured = std::max(m.frontMeasured, b);
    }
  }
  m.rms = std::sqrt(sum / static_cast<double>(n + 1));
  return m;
}

struct Trace {
  std::string caseFile, probe, data;
  double x_m, tEnd_s;
  double timeShift_s = 0.0;  ///< published time + shift = time since the nose entered
};

struct CaseRun {
  std::string probes;  ///< probes.csv
  double entry_s;      ///< run time at which the nose enters: −nose_start_x_m / speed
};

/// Runs a validation case standalone (same path as fluid_node --standalone); cached per case.
const CaseRun& runCase(const std::string& caseFile) {
  static std::map<std::string, CaseRun> done;
  auto it = done.find(caseFile);
  if (it != done.end()) return it->second;
  const auto doc =
      railcosim::config::CaseDocument::fromFile(kSource + "/cases/validation/" + caseFile);
  // One folder per test: ctest runs the tests of one case file in parallel processes.
  const std::string test = testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path dir =
      std::filesystem::path(testing::TempDir()) / ("validation_" + caseFile + "_" + test);
  std::filesystem::remove_all(dir);
  const auto fc = config::readFluidCase(doc);
  app::runStandalone(fc, dir.string());
  const double entry = -fc.spec.train.nose_start_x_m / fc.spec.train.speed_m_s;
  return done.emplace(caseFile, CaseRun{(dir / "probes.csv").string(), entry}).first->second;
}

Metrics runTrace(const Trace& tr) {
  const CaseRun& run = runCase(tr.caseFile);
  Series model = readColumn(run.probes, tr.probe);
  for (double& t : model.t) t -= run.entry_s;  // time since the nose entered, as the data
  Series measured = readColumn(kSource + "/tests/data/validation/" + tr.data, "p_pa");
  for (double& t : measured.t) t += tr.timeShift_s;
  const Metrics m = compare(model, measured, tr.x_m, tr.tEnd_s);
  std::printf(
      "%-28s rms %5.0f  front %5.0f / %5.0f  peak %5.0f / %5.0f  min %5.0f / %5.0f Pa "
      "(model / measured)\n",
      tr.data.c_str(), m.rms, m.frontModel, m.frontMeasured, m.peakModel, m.peakMeasured,
      m.minModel, m.minMeasured);
  return m;
}

// What the measurement's own scatter allows (docs/fluid.md §7): digitising ±30 Pa (Patchway, 3 kPa
// axis) and ±15 Pa (Stanton, 0.5 kPa per division); atmosphere not stated (ρ ±4 % for 278–298 K,
// ±1.5 kPa) and amplitudes scale with ρ; speed ±0.5 % (±1 % in ρU²); 1970s transducer
// calibration a few %: about ±8 % together, tolerance ±10 % (at least 100 Pa, 50 Pa at Stanton:
// three times the digitising error).
double scatter(double measured, double floor_pa) {
  return std::max(0.10 * std::fabs(measured), floor_pa);
}

// The model's documented numbers (docs/fluid.md §7, table "tunnel1d vs measurement"): held to
// ±3 % (≥ 20 Pa) so that a model change that moves them is seen and the table is updated.
void expectDocumented(double value, double documented, const char* what) {
  EXPECT_NEAR(value, documented, std::max(0.03 * std::fabs(documented), 20.0)) << what;
}

struct Documented {
  Trace trace;
  double rms, front, peak, minimum;  // model values [Pa]
};

const std::vector<Documented>& documented() {
  static const std::vector<Documented> rows{
      {{"patchway_1976_mk1.yaml", "wall_100m", "patchway_1976_mk1_100m.csv", 100.0, 35.7},
       189,
       1461,
       2492,
       -1211},
      {{"patchway_1976_mk1.yaml", "wall_500m", "patchway_1976_mk1_500m.csv", 500.0, 35.7},
       306,
       1458,
       2469,
       -1130},
      {{"patchway_1976_mk1.yaml", "wall_900m", "patchway_1976_mk1_900m.csv", 900.0, 35.7},
       243,
       1461,
       1929,
       -1388},
      {{"patchway_1976_hst.yaml", "wall_100m", "patchway_1976_hst_100m.csv", 100.0, 28.1},
       253,
       1800,
       2726,
       -2239},
      // Stanton, Fox & Higton 1979: Fig. 5 (time axis starts 1.26 s after the nose entered), Fig. 6
      // (the same train at 39.5 m/s; 1.22 s), Fig. 8 (one 14.62 m locomotive at 27.4 m/s, no curve
      // at 1030 m; 1.26 s), then the two in-shaft sensors of Figs. 5 and 6 (x: shaft + its length −
      // depth).
      {{"stanton_1979_runa.yaml", "wall_716m", "stanton_1979_runa_716m.csv", 715.85, 38.4, 1.26},
       107,
       497,
       617,
       -694},
      {{"stanton_1979_runa.yaml", "wall_804m", "stanton_1979_runa_804m.csv", 804.45, 38.4, 1.26},
       169,
       497,
       523,
       -675},
      {{"stanton_1979_runa.yaml", "wall_899m", "stanton_1979_runa_899m.csv", 899.45, 38.4, 1.26},
       87,
       483,
       483,
       -532},
      {{"stanton_1979_runa.yaml", "wall_959m", "stanton_1979_runa_959m.csv", 959.1, 38.4, 1.26},
       94,
       435,
       435,
       -559},
      {{"stanton_1979_runa.yaml", "wall_1030m", "stanton_1979_runa_1030m.csv", 1029.63, 38.4, 1.26},
       102,
       435,
       435,
       -660},
      {{"stanton_1979_runa.yaml", "wall_1116m", "stanton_1979_runa_1116m.csv", 1115.91, 38.4, 1.26},
       74,
       433,
       433,
       -501},
      {{"stanton_1979_runa.yaml", "wall_1196m", "stanton_1979_runa_1196m.csv", 1196.24, 38.4, 1.26},
       42,
       320,
       320,
       -312},
      {{"stanton_1979_fig6.yaml", "wall_716m", "stanton_1979_fig6_716m.csv", 715.85, 34.3, 1.22},
       128,
       642,
       767,
       -807},
      {{"stanton_1979_fig6.yaml", "wall_804m", "stanton_1979_fig6_804m.csv", 804.45, 34.3, 1.22},
       201,
       641,
       646,
       -906},
      {{"stanton_1979_fig6.yaml", "wall_899m", "stanton_1979_fig6_899m.csv", 899.45, 34.3, 1.22},
       97,
       628,
       628,
       -586},
      {{"stanton_1979_fig6.yaml", "wall_959m", "stanton_1979_fig6_959m.csv", 959.1, 34.3, 1.22},
       103,
       568,
       568,
       -718},
      {{"stanton_1979_fig6.yaml", "wall_1030m", "stanton_1979_fig6_1030m.csv", 1029.63, 34.3, 1.22},
       125,
       568,
       568,
       -846},
      {{"stanton_1979_fig6.yaml", "wall_1116m", "stanton_1979_fig6_1116m.csv", 1115.91, 34.3, 1.22},
       97,
       567,
       567,
       -575},
      {{"stanton_1979_fig6.yaml", "wall_1196m", "stanton_1979_fig6_1196m.csv", 1196.24, 34.3, 1.22},
       54,
       441,
       441,
       -402},
      {{"stanton_1979_fig8.yaml", "wall_716m", "stanton_1979_fig8_716m.csv", 715.85, 45.0, 1.26},
       67,
       270,
       288,
       -380},
      {{"stanton_1979_fig8.yaml", "wall_804m", "stanton_1979_fig8_804m.csv", 804.45, 45.0, 1.26},
       64,
       269,
       269,
       -397},
      {{"stanton_1979_fig8.yaml", "wall_899m", "stanton_1979_fig8_899m.csv", 899.45, 45.0, 1.26},
       54,
       258,
       258,
       -355},
      {{"stanton_1979_fig8.yaml", "wall_959m", "stanton_1979_fig8_959m.csv", 959.1, 45.0, 1.26},
       59,
       230,
       264,
       -259},
      {{"stanton_1979_fig8.yaml", "wall_1116m", "stanton_1979_fig8_1116m.csv", 1115.91, 45.0, 1.26},
       67,
       227,
       227,
       -328},
      {{"stanton_1979_fig8.yaml", "wall_1196m", "stanton_1979_fig8_1196m.csv", 1196.24, 45.0, 1.26},
       27,
       148,
       148,
       -238},
      {{"stanton_1979_runa.yaml", "shaft_n_17m", "stanton_1979_runa_shaft_17m.csv", 937.27, 38.4,
        1.26},
       68,
       320,
       320,
       -353},
      {{"stanton_1979_runa.yaml", "shaft_n_12m", "stanton_1979_runa_shaft_12m.csv", 942.27, 38.4,
        1.26},
       52,
       247,
       247,
       -329},
      {{"stanton_1979_fig6.yaml", "shaft_n_17m", "stanton_1979_fig6_shaft_17m.csv", 937.27, 34.3,
        1.22},
       111,
       430,
       430,
       -405},
      {{"stanton_1979_fig6.yaml", "shaft_n_12m", "stanton_1979_fig6_shaft_12m.csv", 942.27, 34.3,
        1.22},
       92,
       337,
       337,
       -388},
  };
  return rows;
}

TEST(FullScaleValidationTest, IndexListsEveryTrace) {
  const auto rows = readCsv(kSource + "/tests/data/validation/index.csv");
  ASSERT_EQ(rows.size(), documented().size() + 1);  // header + one row per trace
  for (std::size_t i = 0; i < documented().size(); ++i) {
    const Trace& t = documented()[i].trace;
    EXPECT_EQ(rows[i + 1].at(0), t.caseFile);
    EXPECT_EQ(rows[i + 1].at(1), t.probe);
    EXPECT_EQ(rows[i + 1].at(2), t.data);
    EXPECT_DOUBLE_EQ(std::stod(rows[i + 1].at(3)), t.tEnd_s);
    EXPECT_DOUBLE_EQ(std::stod(rows[i + 1].at(4)), t.timeShift_s);
  }
}

void expectDocumentedMetrics(const Metrics& m, const Documented& d) {
  expectDocumented(m.rms, d.rms, "rms");
  expectDocumented(m.frontModel, d.front, "first front");
  expectDocumented(m.peakModel, d.peak, "peak");
  expectDocumented(m.minModel, d.minimum, "minimum");
}

// Patchway. Peak (nose passing the sensor, after the friction build-up along the train) within
// the measurement's scatter at every sensor; first front within it at 500 m, 900 m and for the
// HST, and within 1.5 times it at 100 m (the known deviation of docs/fluid.md §7: the measured
// front falls by 15 % from 100 m to 900 m, the model's stays level, 14 % low at 100 m). The
// minima are the other known deviation (reflected expansions that cross the train's annulus, 13–31
// % too deep with the 3D entry, 18–44 % without): held at their documented values and checked to be
// no deeper than 1.4 times the measured ones.
void checkTrace(const Documented& d, double frontScatters = 1.0) {
  const Metrics m = runTrace(d.trace);
  EXPECT_NEAR(m.frontModel, m.frontMeasured, frontScatters * scatter(m.frontMeasured, 100.0))
      << d.trace.data;
  EXPECT_NEAR(m.peakModel, m.peakMeasured, scatter(m.peakMeasured, 100.0)) << d.trace.data;
  EXPECT_GT(m.minModel, 1.4 * m.minMeasured) << d.trace.data;
  EXPECT_LT(m.rms, 0.15 * (m.peakMeasured - m.minMeasured)) << d.trace.data;
  expectDocumentedMetrics(m, d);
}

// Stanton (three airshafts; docs/fluid.md §7), the long train: first front and minimum (the train
// passing the sensor) within twice the measurement's scatter at every sensor and within it at
// most (counted by the caller). The fronts beyond it are those nearest the exit portal (1116 m,
// 1196 m; Fig. 6 also 1030 m: the model's front is not cut by the exit's reflected expansion as
// the measured one is), the minima beyond it at Fig. 6's 1116 m and 1196 m (16 % and 13 % too
// shallow).
struct WithinScatter {
  bool front = false, minimum = false;
};
WithinScatter checkStantonTrace(const Documented& d) {
  const Metrics m = runTrace(d.trace);
  const double frontTol = scatter(m.frontMeasured, 50.0);
  const double minTol = scatter(m.minMeasured, 50.0);
  EXPECT_NEAR(m.frontModel, m.frontMeasured, 2.0 * frontTol) << d.trace.data;
  EXPECT_NEAR(m.minModel, m.minMeasured, 2.0 * minTol) << d.trace.data;
  EXPECT_LT(m.rms, 0.15 * (m.peakMeasured - m.minMeasured)) << d.trace.data;
  expectDocumentedMetrics(m, d);
  return {std::fabs(m.frontModel - m.frontMeasured) <= frontTol,
          std::fabs(m.minModel - m.minMeasured) <= minTol};
}

TEST(FullScaleValidationTest, PatchwayMk1At100And500And900m) {
  for (std::size_t i = 0; i < 3; ++i) checkTrace(documented()[i], i == 0 ? 1.5 : 1.0);
}

TEST(FullScaleValidationTest, PatchwayHstAt100m) {
  checkTrace(documented()[3]);
}

/// The documented rows of one case file, its tunnel-wall or its in-shaft probes.
std::vector<const Documented*> rowsOf(const std::string& caseFile, bool shaftProbes = false) {
  std::vector<const Documented*> out;
  for (const Documented& d : documented()) {
    const bool shaft = d.trace.probe.rfind("shaft_", 0) == 0;
    if (d.trace.caseFile == caseFile && shaft == shaftProbes) out.push_back(&d);
  }
  return out;
}

// The long train (Figs. 5 and 6): the minimum is the train passing the sensor.
void checkStantonLongTrainRun(const std::string& caseFile, int fronts, int minima) {
  const auto rows = rowsOf(caseFile);
  ASSERT_EQ(rows.size(), 7u);
  int frontsWithin = 0, minimaWithin = 0;
  for (const Documented* d : rows) {
    const WithinScatter w = checkStantonTrace(*d);
    frontsWithin += w.front ? 1 : 0;
    minimaWithin += w.minimum ? 1 : 0;
  }
  EXPECT_GE(frontsWithin, fronts) << caseFile;
  EXPECT_GE(minimaWithin, minima) << caseFile;
}

TEST(FullScaleValidationTest, StantonWithThreeAirshaftsAtSevenSensors) {
  checkStantonLongTrainRun("stanton_1979_runa.yaml", 5, 6);
}

TEST(FullScaleValidationTest, StantonSameTrainFaster) {
  checkStantonLongTrainRun("stanton_1979_fig6.yaml", 4, 5);
}

// In the north shaft (Figs. 5 and 6, 17.5 m and 12.5 m below its top): the pressure the shaft
// model carries from the junction to the top. First front within the measurement's scatter; rms
// below 15 % of the measured range; the minimum (the reflected expansion at 4.5 s) between half
// and twice the measured one (it is 1 % deeper to 36 % shallower with the 3D entry; 13–80 %
// deeper without).
TEST(FullScaleValidationTest, StantonInShaftSensors) {
  for (const char* run : {"stanton_1979_runa.yaml", "stanton_1979_fig6.yaml"}) {
    const auto rows = rowsOf(run, true);
    ASSERT_EQ(rows.size(), 2u) << run;
    for (const Documented* d : rows) {
      const Metrics m = runTrace(d->trace);
      EXPECT_GT(m.minModel, 2.0 * m.minMeasured) << d->trace.data;
      EXPECT_LT(m.minModel, 0.5 * m.minMeasured) << d->trace.data;
      EXPECT_NEAR(m.frontModel, m.frontMeasured, scatter(m.frontMeasured, 50.0)) << d->trace.data;
      EXPECT_LT(m.rms, 0.15 * (m.peakMeasured - m.minMeasured)) << d->trace.data;
      expectDocumentedMetrics(m, *d);
    }
  }
}

// The single locomotive (Fig. 8): with the 3D entry its first fronts and minima (steep reflected
// expansions, 68–74 % too deep without it) are within the measurement's scatter at all six
// sensors; rms below 15 % of the measured range (a small range, 400–660 Pa).
TEST(FullScaleValidationTest, StantonSingleLocomotive) {
  const auto rows = rowsOf("stanton_1979_fig8.yaml");
  ASSERT_EQ(rows.size(), 6u);
  for (const Documented* d : rows) {
    const Metrics m = runTrace(d->trace);
    EXPECT_NEAR(m.minModel, m.minMeasured, scatter(m.minMeasured, 50.0)) << d->trace.data;
    EXPECT_NEAR(m.frontModel, m.frontMeasured, scatter(m.frontMeasured, 50.0)) << d->trace.data;
    EXPECT_LT(m.rms, 0.15 * (m.peakMeasured - m.minMeasured)) << d->trace.data;
    expectDocumentedMetrics(m, *d);
  }
}

}  // namespace
}  // namespace railcosim::fluid::app
