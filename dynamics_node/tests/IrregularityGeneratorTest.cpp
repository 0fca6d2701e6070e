// Track irregularity samples against their target spectra: TB/T 3352-2014 (Chinese ballastless)
// and the German high-speed spectra (references.md), checked with Welch (1967) estimates.
#include "dynamics_node/core/track/IrregularityGenerator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "dynamics_node/core/track/ChinaBallastlessSpectrum.hpp"
#include "dynamics_node/core/track/GermanSpectrum.hpp"
#include "dynamics_node/core/track/WelchPsd.hpp"

namespace railcosim::dynamics::track {

namespace {

// Band variance ∫ S df by the trapezoidal rule on a fine logarithmic grid (independent of the
// generator's frequency lines).
double bandVariance(const IrregularitySpectrum& s, Component c, double f0, double f1) {
  const int n = 20000;
  double sum = 0.0, fp = f0, sp = s.psd(c, f0);
  for (int i = 1; i <= n; ++i) {
    const double f = f0 * std::pow(f1 / f0, static_cast<double>(i) / n);
    const double v = s.psd(c, f);
    sum += 0.5 * (v + sp) * (f - fp);
    fp = f, sp = v;
  }
  return sum;
}

double variance(const std::vector<double>& x) {
  const double m = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
  double v = 0.0;
  for (double e : x) v += (e - m) * (e - m);
  return v / x.size();
}

// exp(mean log(estimate / target)) over the Welch bins strictly inside the band.
double logMeanRatio(const PsdEstimate& e, const IrregularitySpectrum& s, Component c, double f0,
                    double f1) {
  double acc = 0.0;
  int n = 0;
  const double df = e.f_per_m[1];
  for (std::size_t k = 1; k < e.f_per_m.size(); ++k) {
    const double f = e.f_per_m[k];
    if (f < f0 + 3 * df || f > f1 - 3 * df) continue;  // window leakage at the band edges
    acc += std::log(e.psd[k] / s.psd(c, f));
    ++n;
  }
  return std::exp(acc / n);
}

void checkSpectrum(const IrregularitySpectrum& spec, double lambdaMin, double lambdaMax) {
  GenerationParams p;
  p.length_m = 20000.0;
  p.dx_m = 0.25;
  p.seed = 20240601;
  p.lambdaMin_m = lambdaMin;
  p.lambdaMax_m = lambdaMax;
  const auto s = IrregularityGenerator::generate(spec, p);
  for (Component c : kComponents) {
    const auto& x = s.of(c);
    // Expected rms = √(∫ S df over the band); Riemann sum of the lines vs integral: < 3 %.
    const double target = bandVariance(spec, c, 1.0 / lambdaMax, 1.0 / lambdaMin);
    EXPECT_NEAR(std::sqrt(variance(x) / target), 1.0, 0.03)
        << spec.name() << " " << componentName(c);
    // Welch with 2048 m segments (bin 4.9e-4 1/m): log-averaged ratio within ±20 %.
    const auto e = WelchPsd::estimate(x, p.dx_m, 8192);
    const double r = logMeanRatio(e, spec, c, 1.0 / lambdaMax, 1.0 / lambdaMin);
    EXPECT_GT(r, 0.8) << spec.name() << " " << componentName(c);
    EXPECT_LT(r, 1.2) << spec.name() << " " << componentName(c);
    // Outside the band the sample has no power.
    double outside = 0.0;
    for (std::size_t k = 1; k < e.f_per_m.size(); ++k) {
      if (e.f_per_m[k] > 1.3 / lambdaMin) outside = std::max(outside, e.psd[k]);
    }
    EXPECT_LT(outside, 1e-3 * spec.psd(c, 1.0 / lambdaMin)) << componentName(c);
  }
}

}  // namespace

TEST(IrregularityGeneratorTest, ChinaBallastlessRecoversTargetPsdAndRms) {
  checkSpectrum(ChinaBallastlessSpectrum{}, 2.0, 120.0);
}

TEST(IrregularityGeneratorTest, GermanLowRecoversTargetPsdAndRms) {
  checkSpectrum(GermanSpectrum(GermanSpectrum::Level::Low), 1.0, 120.0);
}

// Same seed: bit-identical sample; another seed: an uncorrelated one with the same rms.
TEST(IrregularityGeneratorTest, ReproducibleFromSeed) {
  const ChinaBallastlessSpectrum spec;
  GenerationParams p;
  p.length_m = 4000.0;
  p.dx_m = 0.25;
  p.seed = 7;
  const auto a = IrregularityGenerator::generate(spec, p);
  const auto b = IrregularityGenerator::generate(spec, p);
  p.seed = 8;
  const auto c = IrregularityGenerator::generate(spec, p);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(a.value[k], b.value[k]);
    EXPECT_NE(a.value[k], c.value[k]);
    double ab = 0.0, aa = 0.0, cc = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ab += a.value[k][i] * c.value[k][i];
      aa += a.value[k][i] * a.value[k][i];
      cc += c.value[k][i] * c.value[k][i];
    }
    EXPECT_LT(std::fabs(ab / std::sqrt(aa * cc)), 0.3);
    EXPECT_NEAR(aa / cc, 1.0, 1e-9);  // deterministic amplitudes: equal variance
  }
  // Components use independent phase streams.
  EXPECT_NE(a.value[0], a.value[1]);
}

// TB/T 3352 segments join continuously at their break points (the published fit).
TEST(IrregularityGeneratorTest, ChinaSpectrumIsContinuousAtBreaks) {
  const ChinaBallastlessSpectrum s;
  const std::pair<Component, double> breaks[] = {
      {Component::Vertical, 0.0187},   {Component::Vertical, 0.0474},
      {Component::Vertical, 0.1533},   {Component::Alignment, 0.0450},
      {Component::Alignment, 0.1234},  {Component::CrossLevel, 0.0258},
      {Component::CrossLevel, 0.1163}, {Component::Gauge, 0.1090},
      {Component::Gauge, 0.2938}};
  for (const auto& [c, f] : breaks) {
    EXPECT_NEAR(s.psd(c, f * (1 - 1e-9)) / s.psd(c, f * (1 + 1e-9)), 1.0, 0.02)
        << componentName(c) << " at " << f;
  }
}

TEST(IrregularityGeneratorTest, RejectsBadParameters) {
  const ChinaBallastlessSpectrum s;
  GenerationParams p;
  p.dx_m = 0.6;  // λmin = 1 m < 2 dx
  EXPECT_THROW(IrregularityGenerator::generate(s, p), std::invalid_argument);
  p = {};
  p.lambdaMax_m = 0.5;
  EXPECT_THROW(IrregularityGenerator::generate(s, p), std::invalid_argument);
  p = {};
  p.length_m = -1;
  EXPECT_THROW(IrregularityGenerator::generate(s, p), std::invalid_argument);
}

}  // namespace railcosim::dynamics::track
