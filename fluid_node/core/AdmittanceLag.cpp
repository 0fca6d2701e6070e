#include "fluid_node/core/AdmittanceLag.hpp"

#include <cmath>

namespace railcosim::fluid::core {

double AdmittanceLag::update(double g, double dt) {
  if (tau_s_ <= 0.0 || dt <= 0.0) {
    output_ = g;
  } else {
    // F_{n+1} = a F_n + g_{n+1} − a g_n − (g_{n+1} − g_n)(τ/Δt)(1 − a), a = e^{−Δt/τ}.
    const double a = std::exp(-dt / tau_s_);
    output_ = a * output_ + g - a * lastInput_ - (g - lastInput_) * (tau_s_ / dt) * (1.0 - a);
  }
  lastInput_ = g;
  return output_;
}

}  // namespace railcosim::fluid::core
