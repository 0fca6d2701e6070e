#include "dynamics_node/core/track/GermanSpectrum.hpp"

#include <cmath>

namespace railcosim::dynamics::track {
namespace {
constexpr double kOmegaC = 0.8246, kOmegaR = 0.0206, kOmegaS = 0.4380, kB = 0.75;
}  // namespace

GermanSpectrum::GermanSpectrum(Level level) : level_(level) {
  if (level == Level::Low) {
    av_ = 4.032e-7, aa_ = 2.119e-7, ag_ = 5.32e-8;
  } else {
    av_ = 1.080e-6, aa_ = 6.125e-7, ag_ = 1.032e-7;
  }
}

double GermanSpectrum::psdOmega(Component c, double w) const {
  const double w2 = w * w, c2 = kOmegaC * kOmegaC;
  const double base = (w2 + kOmegaR * kOmegaR) * (w2 + c2);
  switch (c) {
    case Component::Vertical:
      return av_ * c2 / base;
    case Component::Alignment:
      return aa_ * c2 / base;
    case Component::CrossLevel:
      return av_ / (kB * kB) * c2 * w2 / (base * (w2 + kOmegaS * kOmegaS));
    case Component::Gauge:
      return ag_ * c2 * w2 / (base * (w2 + kOmegaS * kOmegaS));
  }
  return 0.0;
}

double GermanSpectrum::psd(Component c, double f) const {
  if (!(f > 0.0)) return 0.0;
  const double s = 2.0 * M_PI * psdOmega(c, 2.0 * M_PI * f);
  return c == Component::CrossLevel ? s * (2.0 * kB) * (2.0 * kB) : s;
}

}  // namespace railcosim::dynamics::track
