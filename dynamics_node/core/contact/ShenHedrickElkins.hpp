#pragma once

#include "dynamics_node/core/contact/CreepInput.hpp"
#include "dynamics_node/core/contact/KalkerCoefficients.hpp"

namespace railcosim::dynamics::contact {

/// Shen, Hedrick & Elkins (1983) saturation of Kalker's linear forces (references.md): with the
/// linear resultant F and u = F/(μN), all components are scaled by
///   ε = (u − u²/3 + u³/27)/u for u ≤ 3, ε = 1/u for u > 3,
/// so the resultant never exceeds μN and approaches it for large creepage. The lateral force
/// includes the linear spin term before saturation; the spin moment is scaled by the same ε
/// (an assumption; docs/contact.md §5).
class ShenHedrickElkins {
 public:
  static CreepForce forces(const CreepInput& in, const KalkerCoefficientSet& c);
  static CreepForce forces(const CreepInput& in) {
    return forces(in, KalkerCoefficients::at(in.a_m / in.b_m, in.poisson));
  }
  /// The reduction factor ε(u).
  static double reduction(double u);
};

}  // namespace railcosim::dynamics::contact
