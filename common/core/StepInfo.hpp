#pragma once

#include <cstdint>

namespace railcosim::core {

/// Identifies one sub-iteration of one physical step t_n -> t_n + dt.
struct StepInfo {
  std::uint32_t step = 0;       ///< physical step n
  std::uint32_t iteration = 0;  ///< sub-iteration k
  double t_s = 0.0;             ///< [s] t_n, start of the step
  double dt_s = 0.0;            ///< [s] step size
  double endTime() const { return t_s + dt_s; }
  /// Step n of a run of constant dt as the coupler sends it: t_n = n·dt (docs/protocol.md §4;
  /// not t_(n−1) + dt, which differs in the last bit for about a third of the steps).
  static StepInfo onGrid(std::uint32_t n, double dt) {
    return StepInfo{n, 0, static_cast<double>(n) * dt, dt};
  }
};

}  // namespace railcosim::core
