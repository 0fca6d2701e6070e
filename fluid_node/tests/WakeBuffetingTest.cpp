// Seeded wake buffeting of the tail car: reproducible from the seed, unit variance, and the
// correlation time of an Ornstein–Uhlenbeck process with corner frequency f_c = St·V/h.
#include "fluid_node/core/WakeBuffeting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace railcosim::fluid::core {
namespace {

std::vector<double> series(const BuffetingSpec& spec, std::uint64_t steps, double dt, double v) {
  const WakeBuffeting b(spec);
  WakeBuffeting::State s;
  std::vector<double> out;
  for (std::uint64_t n = 0; n < steps; ++n) {
    s = b.advance(s, n, dt, v);
    out.push_back(s.lift);
  }
  return out;
}

TEST(WakeBuffetingTest, ReproducibleUnitVarianceWithStrouhalCorrelation) {
  BuffetingSpec spec;
  spec.enabled = true;
  spec.seed = 42;
  const double dt = 0.001;
  const double v = 100.0;
  const std::vector<double> a = series(spec, 200000, dt, v);
  EXPECT_EQ(a, series(spec, 200000, dt, v));  // same seed, same numbers
  spec.seed = 43;
  EXPECT_NE(a, series(spec, 200000, dt, v));
  double mean = 0.0;
  for (double x : a) mean += x;
  mean /= static_cast<double>(a.size());
  double var = 0.0;
  for (double x : a) var += (x - mean) * (x - mean);
  var /= static_cast<double>(a.size());
  // 200 s of a process with correlation time 1/(2π f_c) ≈ 0.03 s: ~7000 independent samples.
  EXPECT_NEAR(mean, 0.0, 0.05);
  EXPECT_NEAR(var, 1.0, 0.08);
  // Lag-k autocorrelation of an OU process: exp(−2π f_c k dt).
  const double fc = spec.strouhal * v / spec.height_m;
  const std::size_t lag = 20;
  double acf = 0.0;
  for (std::size_t i = lag; i < a.size(); ++i) acf += (a[i] - mean) * (a[i - lag] - mean);
  acf /= static_cast<double>(a.size() - lag) * var;
  EXPECT_NEAR(acf, std::exp(-2.0 * 3.14159265358979 * fc * lag * dt), 0.05);
}

}  // namespace
}  // namespace railcosim::fluid::core
