#pragma once

#include "dynamics_node/core/contact/CreepInput.hpp"
#include "dynamics_node/core/contact/KalkerCoefficients.hpp"

namespace railcosim::dynamics::contact {

/// Kalker's linear theory (references.md; Kalker 1990): with c = √(ab),
///   Fx = −G c² C11 ξ,  Fy = −G c² C22 η − G c³ C23 φ,  Mz = G c³ C23 η − G c⁴ C33 φ.
/// No friction limit: valid for small creepages only.
class LinearCreep {
 public:
  static CreepForce forces(const CreepInput& in, const KalkerCoefficientSet& c);
  static CreepForce forces(const CreepInput& in) {
    return forces(in, KalkerCoefficients::at(in.a_m / in.b_m, in.poisson));
  }
};

}  // namespace railcosim::dynamics::contact
