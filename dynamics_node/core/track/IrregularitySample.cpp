#include "dynamics_node/core/track/IrregularitySample.hpp"

#include <utility>

namespace railcosim::dynamics::track {

IrregularitySample IrregularitySample::measured(double x0_m, double dx_m,
                                                std::array<std::vector<double>, 4> values) {
  IrregularitySample s;
  s.x0_m = x0_m;
  s.dx_m = dx_m;
  s.periodic = false;
  const std::size_t n = values[0].size();
  for (int c = 0; c < 4; ++c) {
    auto& val = values[static_cast<std::size_t>(c)];
    std::vector<double> d;
    d.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? i : i + 1;
      d.push_back((val[hi] - val[lo]) / (static_cast<double>(hi - lo) * dx_m));
    }
    s.value[static_cast<std::size_t>(c)] = std::move(val);
    s.slope[static_cast<std::size_t>(c)] = std::move(d);
  }
  return s;
}

}  // namespace railcosim::dynamics::track
