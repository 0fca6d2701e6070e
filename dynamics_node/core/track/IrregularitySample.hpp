#pragma once

#include <array>
#include <vector>

#include "dynamics_node/core/track/IrregularitySpectrum.hpp"

namespace railcosim::dynamics::track {

/// Irregularities of one track sampled at x = x0 + i·dx, i = 0 … n−1 (docs/track.md §1):
/// value[c][i] [m] and its slope d/dx slope[c][i] [-] for each Component. A generated sample is
/// periodic with period n·dx.
struct IrregularitySample {
  double x0_m = 0.0;
  double dx_m = 0.0;
  bool periodic = false;
  std::array<std::vector<double>, 4> value;
  std::array<std::vector<double>, 4> slope;

  /// A measured (not periodic) sample from its values [m] at x0 + i·dx, one vector per
  /// Component; slopes by central differences (one-sided at the ends).
  static IrregularitySample measured(double x0_m, double dx_m,
                                     std::array<std::vector<double>, 4> values);

  std::size_t size() const { return value[0].size(); }
  const std::vector<double>& of(Component c) const { return value[static_cast<int>(c)]; }
};

}  // namespace railcosim::dynamics::track
