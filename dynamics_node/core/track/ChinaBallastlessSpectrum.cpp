#include "dynamics_node/core/track/ChinaBallastlessSpectrum.hpp"

#include <cmath>

namespace railcosim::dynamics::track {
namespace {

struct Segments {
  int count;
  double breaks[3];  // upper frequency limit of segment i [1/m]
  double A[4];
  double n[4];
};

// TB/T 3352-2014 fitted coefficients (references.md, "Track irregularity spectra").
constexpr Segments kVertical = {4,
                                {0.0187, 0.0474, 0.1533},
                                {1.0544e-5, 3.5588e-3, 1.9784e-2, 3.9488e-4},
                                {3.3891, 1.9271, 1.3643, 3.4516}};
constexpr Segments kAlignment = {3,
                                 {0.0450, 0.1234, 0.0},
                                 {3.9513e-3, 1.1047e-2, 7.5633e-4, 0.0},
                                 {1.8670, 1.5354, 2.8171, 0.0}};
constexpr Segments kCrossLevel = {3,
                                  {0.0258, 0.1163, 0.0},
                                  {3.6148e-3, 4.3685e-2, 4.5867e-3, 0.0},
                                  {1.7278, 1.0461, 2.0939, 0.0}};
constexpr Segments kGauge = {3,
                             {0.1090, 0.2938, 0.0},
                             {5.4978e-2, 5.0701e-3, 1.8778e-4, 0.0},
                             {0.8282, 1.9037, 4.5948, 0.0}};

double evaluate(const Segments& s, double f) {
  int i = 0;
  while (i < s.count - 1 && f > s.breaks[i]) ++i;
  return s.A[i] * std::pow(f, -s.n[i]);
}

}  // namespace

double ChinaBallastlessSpectrum::psd(Component c, double f) const {
  if (!(f > 0.0)) return 0.0;
  const Segments* s = &kVertical;
  switch (c) {
    case Component::Vertical:
      s = &kVertical;
      break;
    case Component::Alignment:
      s = &kAlignment;
      break;
    case Component::CrossLevel:
      s = &kCrossLevel;
      break;
    case Component::Gauge:
      s = &kGauge;
      break;
  }
  return evaluate(*s, f) * 1e-6;  // mm² → m²
}

}  // namespace railcosim::dynamics::track
