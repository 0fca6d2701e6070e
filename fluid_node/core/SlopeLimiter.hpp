#pragma once

#include <algorithm>
#include <cmath>

#include "fluid_node/core/FluidSpec.hpp"

namespace railcosim::fluid::core {

/// Limited slope from the backward and forward differences (TVD limiters, Toro §13.8;
/// van Leer 1974; monotonized central: van Leer 1977).
inline double limitedSlope(Limiter limiter, double back, double fwd) {
  if (back * fwd <= 0.0) return 0.0;
  switch (limiter) {
    case Limiter::Minmod:
      return std::fabs(back) < std::fabs(fwd) ? back : fwd;
    case Limiter::VanLeer:
      return 2.0 * back * fwd / (back + fwd);
    case Limiter::MonotonizedCentral: {
      const double s = back > 0.0 ? 1.0 : -1.0;
      return s *
             std::min({2.0 * std::fabs(back), 2.0 * std::fabs(fwd), 0.5 * std::fabs(back + fwd)});
    }
  }
  return 0.0;
}

}  // namespace railcosim::fluid::core
