#pragma once

#include "dynamics_node/core/contact/CreepInput.hpp"
#include "dynamics_node/core/contact/KalkerCoefficients.hpp"

namespace railcosim::dynamics::contact {

/// Kalker's FASTSIM (Kalker 1982, "A fast algorithm for the simplified theory of rolling
/// contact", VSD 11) on an elliptical grid: `strips` strips across y (midpoints), `elements`
/// elements along x per strip, marching from the leading edge x = a(y) to the trailing edge.
/// Flexibilities (references.md): L1 = 8a/(3 C11 G), L2 = 8a/(3 C22 G),
/// L3 = π a √(a/b)/(4 C23 G). The traction bound is μ times the parabolic pressure
/// 2N/(πab)(1 − x²/a² − y²/b²) of the simplified theory, normalised so that its discrete sum is
/// exactly N. In adhesion the traction is integrated exactly; forces use the trapezoidal rule in
/// x. No allocation: usable in the right-hand side.
class Fastsim {
 public:
  Fastsim(int strips = 20, int elements = 20);

  CreepForce forces(const CreepInput& in, const KalkerCoefficientSet& c) const;
  CreepForce forces(const CreepInput& in) const {
    return forces(in, KalkerCoefficients::at(in.a_m / in.b_m, in.poisson));
  }

 private:
  int strips_, elements_;
};

}  // namespace railcosim::dynamics::contact
