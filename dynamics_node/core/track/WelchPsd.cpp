#include "dynamics_node/core/track/WelchPsd.hpp"

#include <cmath>
#include <stdexcept>

#include "dynamics_node/core/track/FftwPlan.hpp"

namespace railcosim::dynamics::track {

PsdEstimate WelchPsd::estimate(const std::vector<double>& x, double dx, int segmentLength) {
  if (segmentLength < 8) throw std::invalid_argument("Welch: segment length must be >= 8");
  if (!(dx > 0.0)) throw std::invalid_argument("Welch: sample spacing must be > 0");
  const std::size_t m = static_cast<std::size_t>(segmentLength);
  if (x.size() < m) {
    throw std::invalid_argument("Welch: the record (" + std::to_string(x.size()) +
                                " samples) is shorter than one segment (" + std::to_string(m) +
                                ")");
  }
  std::vector<double> w(m);
  double w2 = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    w[i] = 0.5 * (1.0 - std::cos(2.0 * M_PI * static_cast<double>(i) / static_cast<double>(m)));
    w2 += w[i] * w[i];
  }
  FftwPlan plan(m, FftwPlan::Direction::RealToComplex);
  PsdEstimate out;
  const std::size_t nb = m / 2 + 1;
  out.psd.assign(nb, 0.0);
  out.f_per_m.resize(nb);
  for (std::size_t k = 0; k < nb; ++k) out.f_per_m[k] = static_cast<double>(k) / (m * dx);
  const std::size_t hop = m / 2;
  for (std::size_t start = 0; start + m <= x.size(); start += hop) {
    double mean = 0.0;
    for (std::size_t i = 0; i < m; ++i) mean += x[start + i];
    mean /= static_cast<double>(m);
    for (std::size_t i = 0; i < m; ++i) plan.real()[i] = (x[start + i] - mean) * w[i];
    plan.execute();
    for (std::size_t k = 0; k < nb; ++k) {
      const double re = plan.spectrum()[k][0], im = plan.spectrum()[k][1];
      const double one = (k == 0 || (m % 2 == 0 && k == m / 2)) ? 1.0 : 2.0;
      out.psd[k] += one * (re * re + im * im) * dx / w2;
    }
    ++out.segments;
  }
  for (double& v : out.psd) v /= out.segments;
  return out;
}

}  // namespace railcosim::dynamics::track
