#pragma once

#include <cstdint>

#include "fluid_node/core/FluidSpec.hpp"

namespace railcosim::fluid::core {

/// Seeded random wake buffeting of the tail car: two independent Ornstein–Uhlenbeck processes
/// (unit variance, corner frequency f_c = St·V/h) scale the lift and side-force coefficient
/// fluctuations. The random numbers are a hash of (seed, step, component), so a redo of a step
/// from its checkpoint draws the same numbers and the run is reproducible from the seed.
class WakeBuffeting {
 public:
  explicit WakeBuffeting(const BuffetingSpec& spec) : spec_(spec) {}

  struct State {
    double lift = 0.0;  ///< unit-variance process values
    double side = 0.0;
  };

  bool enabled() const { return spec_.enabled; }
  /// Advances the processes over one coupling step (index step) of length dt at speed V.
  State advance(const State& s, std::uint64_t step, double dt_s, double speed_m_s) const;
  /// Coefficient fluctuations (ΔC_L, ΔC_Y) of a state.
  double liftCoefficient(const State& s) const { return spec_.lift_rms * s.lift; }
  double sideCoefficient(const State& s) const { return spec_.side_rms * s.side; }

 private:
  double gaussian(std::uint64_t step, std::uint64_t component) const;
  BuffetingSpec spec_;
};

}  // namespace railcosim::fluid::core
