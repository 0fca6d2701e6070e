#include "dynamics_node/core/contact/ShenHedrickElkins.hpp"

#include <cmath>

#include "dynamics_node/core/contact/LinearCreep.hpp"

namespace railcosim::dynamics::contact {

double ShenHedrickElkins::reduction(double u) {
  if (u <= 0.0) return 1.0;
  if (u <= 3.0) return 1.0 - u / 3.0 + u * u / 27.0;
  return 1.0 / u;
}

CreepForce ShenHedrickElkins::forces(const CreepInput& in, const KalkerCoefficientSet& c) {
  CreepForce f = LinearCreep::forces(in, c);
  const double limit = in.friction * in.normalLoad_N;
  if (!(limit > 0.0)) return {};
  // √(Fx² + Fy²) rather than hypot (a tenth of its cost): creep forces are far from overflow.
  const double u = std::sqrt(f.fx_N * f.fx_N + f.fy_N * f.fy_N) / limit;
  const double eps = reduction(u);
  f.fx_N *= eps;
  f.fy_N *= eps;
  f.mz_Nm *= eps;
  return f;
}

}  // namespace railcosim::dynamics::contact
