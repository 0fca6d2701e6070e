#include "dynamics_node/core/contact/LinearCreep.hpp"

#include <cmath>

namespace railcosim::dynamics::contact {

CreepForce LinearCreep::forces(const CreepInput& in, const KalkerCoefficientSet& c) {
  const double ab = in.a_m * in.b_m;
  const double g = in.shearModulus_Pa;
  const double ab15 = ab * std::sqrt(ab);
  CreepForce f;
  f.fx_N = -g * ab * c.c11 * in.xi;
  f.fy_N = -g * ab * c.c22 * in.eta - g * ab15 * c.c23 * in.phi_1pm;
  f.mz_Nm = g * ab15 * c.c23 * in.eta - g * ab * ab * c.c33 * in.phi_1pm;
  return f;
}

}  // namespace railcosim::dynamics::contact
