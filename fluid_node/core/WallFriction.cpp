#include "fluid_node/core/WallFriction.hpp"

#include <cmath>
#include <stdexcept>

namespace railcosim::fluid::core {

double fullyRoughDarcyFactor(double roughness_m, double hydraulicDiameter_m) {
  if (roughness_m <= 0.0) return 0.0;
  const double relative = roughness_m / (3.7 * hydraulicDiameter_m);
  if (!(relative < 1.0)) throw std::invalid_argument("roughness larger than the duct");
  const double inv = -2.0 * std::log10(relative);
  return 1.0 / (inv * inv);
}

}  // namespace railcosim::fluid::core
