// Runtime evaluation of irregularities and the measured-CSV reader.
#include "dynamics_node/core/track/TrackIrregularity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "dynamics_node/core/track/ChinaBallastlessSpectrum.hpp"
#include "dynamics_node/core/track/IrregularityGenerator.hpp"
#include "dynamics_node/io/IrregularityCsv.hpp"

using railcosim::dynamics::io::IrregularityCsv;

namespace railcosim::dynamics::track {

// A single harmonic sampled at 10 points per wavelength: cubic Hermite with exact slopes has the
// error bound h^4 max|f(4)| / 384 (de Boor, A Practical Guide to Splines, ch. II), here
// 4.06e-4 of the amplitude; the measured error must stay within it.
TEST(TrackIrregularityTest, HermiteWithExactSlopesIsAccurate) {
  IrregularitySample s;
  s.dx_m = 0.1;
  s.periodic = true;
  const double lambda = 1.0, amp = 1e-3;
  const int n = 1000;  // 100 m: whole number of wavelengths
  for (int c = 0; c < 4; ++c) {
    for (int i = 0; i < n; ++i) {
      const double x = i * s.dx_m;
      s.value[c].push_back(amp * std::sin(2 * M_PI * x / lambda + c));
      s.slope[c].push_back(amp * 2 * M_PI / lambda * std::cos(2 * M_PI * x / lambda + c));
    }
  }
  const TrackIrregularity t(s);
  double worst = 0.0, worstSlope = 0.0;
  for (double x = 0.013; x < 100.0; x += 0.0371) {
    double d = 0.0;
    const double v = t.component(Component::Vertical, x, &d);
    worst = std::max(worst, std::fabs(v - amp * std::sin(2 * M_PI * x / lambda)));
    worstSlope = std::max(worstSlope,
                          std::fabs(d - amp * 2 * M_PI / lambda * std::cos(2 * M_PI * x / lambda)));
  }
  const double bound = std::pow(s.dx_m, 4) * std::pow(2 * M_PI / lambda, 4) * amp / 384.0;
  EXPECT_LT(worst, 1.001 * bound);
  EXPECT_GT(worst, 0.5 * bound);  // the bound is sharp, so a worse scheme would fail
  EXPECT_LT(worstSlope, 2e-3 * amp * 2 * M_PI / lambda);
  // Periodic wrap.
  EXPECT_NEAR(t.component(Component::Gauge, 100.37), t.component(Component::Gauge, 0.37), 1e-15);
}

// Rails from components: z_L,R = v ± c/2, y_L,R = a ± g/2 (docs/track.md §1).
TEST(TrackIrregularityTest, MapsComponentsToRails) {
  IrregularitySample s;
  s.dx_m = 1.0;
  const double vals[4] = {2e-3, -1e-3, 4e-3, 6e-3};
  for (int c = 0; c < 4; ++c) {
    s.value[c].assign(3, vals[c]);
    s.slope[c].assign(3, 0.0);
  }
  const auto r = TrackIrregularity(s).at(1.3);
  EXPECT_NEAR(r.zLeft_m - r.zRight_m, 4e-3, 1e-15);  // cross-level = z_left − z_right
  EXPECT_NEAR(0.5 * (r.zLeft_m + r.zRight_m), 2e-3, 1e-15);
  EXPECT_NEAR(r.yLeft_m - r.yRight_m, 6e-3, 1e-15);  // gauge widening
  EXPECT_NEAR(0.5 * (r.yLeft_m + r.yRight_m), -1e-3, 1e-15);
}

// Generated → CSV → read back: same values; the CSV validator names what is wrong.
TEST(TrackIrregularityTest, CsvRoundTripAndValidation) {
  GenerationParams p;
  p.length_m = 500.0;
  p.dx_m = 0.25;
  const auto g = IrregularityGenerator::generate(ChinaBallastlessSpectrum{}, p);
  std::stringstream ss;
  IrregularityCsv::write(g, ss);
  const auto r = IrregularityCsv::read(ss, "roundtrip");
  ASSERT_EQ(r.size(), g.size());
  EXPECT_DOUBLE_EQ(r.dx_m, 0.25);
  for (std::size_t i = 0; i < g.size(); i += 97) {
    EXPECT_NEAR(r.value[2][i], g.value[2][i], 1e-9 * std::fabs(g.value[2][i]) + 1e-15);
  }
  // Central-difference slopes approximate the spectral ones for the long waves.
  const TrackIrregularity tr(r);
  EXPECT_FALSE(tr.covers(600.0));

  auto bad = [](const std::string& text, const std::string& expect) {
    std::stringstream in(text);
    try {
      IrregularityCsv::read(in, "t.csv");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  };
  const std::string h = std::string(IrregularityCsv::kHeader) + "\n";
  bad("x,v\n0,0\n", "header");
  bad(h + "0,0,0,0,0\n1,0,0,0\n", "expected 5 fields");
  bad(h + "0,0,0,0,0\n1,0,abc,0,0\n2,0,0,0,0\n3,0,0,0,0\n", "alignment_m");
  bad(h + "0,0,0,0,0\n1,0,0,0,0\n0.5,0,0,0,0\n3,0,0,0,0\n", "strictly increasing");
  bad(h + "0,0,0,0,0\n1,0,0,0,0\n2.5,0,0,0,0\n3,0,0,0,0\n", "uniformly spaced");
  bad(h + "0,0,0,0,0\n", "at least 4 rows");
}

}  // namespace railcosim::dynamics::track
