#include "dynamics_node/core/vehicle/RideIndices.hpp"

#include <cmath>
#include <stdexcept>

#include "dynamics_node/core/track/FftwPlan.hpp"
#include "dynamics_node/core/vehicle/LateralStabilityMonitor.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

double weighting(double f, RideIndices::Direction d) {
  if (d == RideIndices::Direction::Vertical) {
    if (f < 5.9) return 0.325 * f * f;
    if (f < 20.0) return 400.0 / (f * f);
    return 1.0;
  }
  if (f < 5.4) return 0.8 * f * f;
  if (f < 26.0) return 650.0 / (f * f);
  return 1.0;
}

}  // namespace

double RideIndices::sperling(const std::vector<double>& acc, double dt_s, Direction direction) {
  const std::size_t n = acc.size();
  if (n < 16 || !(dt_s > 0.0)) throw std::invalid_argument("sperling: record too short");
  double mean = 0.0;
  for (double a : acc) mean += a;
  mean /= static_cast<double>(n);
  const double T = static_cast<double>(n) * dt_s;
  // The DFT lines of the record by FFTW (X_k = sum a_i exp(-2 pi i k i / n)); only the 0.5-40 Hz
  // lines are used. (Formerly a direct sum per line: the same lines, O(n) cos/sin per line,
  // 0.4 s for the paper run's 18 indices at its end.)
  track::FftwPlan fft(n, track::FftwPlan::Direction::RealToComplex);
  for (std::size_t i = 0; i < n; ++i) fft.real()[i] = acc[i] - mean;
  fft.execute();
  double sum = 0.0;
  const auto kMin = static_cast<std::size_t>(std::ceil(0.5 * T));
  const auto kMax = static_cast<std::size_t>(std::floor(std::min(40.0, 0.5 / dt_s) * T));
  for (std::size_t k = std::max<std::size_t>(kMin, 1); k <= kMax && k < n / 2; ++k) {
    const double re = fft.spectrum()[k][0], im = fft.spectrum()[k][1];
    const double amp_cm = 2.0 * std::hypot(re, im) / static_cast<double>(n) * 100.0;
    const double f = static_cast<double>(k) / T;
    sum += amp_cm * amp_cm * amp_cm * weighting(f, direction) / f;
  }
  return sum > 0.0 ? 0.896 * std::pow(sum, 0.1) : 0.0;
}

RideIndices::Stability RideIndices::bogieLateralStability(const std::vector<double>& acc,
                                                          double dt_s, double limit) {
  if (acc.size() < 3) return {};
  LateralStabilityMonitor m(dt_s, limit);
  for (double a : acc) m.add(a);
  return m.result();
}

}  // namespace railcosim::dynamics::vehicle
