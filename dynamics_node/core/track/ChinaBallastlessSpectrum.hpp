#pragma once

#include "dynamics_node/core/track/IrregularitySpectrum.hpp"

namespace railcosim::dynamics::track {

/// Chinese high-speed ballastless track spectrum, TB/T 3352-2014 (references.md): piecewise
/// S(f) = A f^(−n) between break points, f in 1/m, S in mm²/(1/m), defined for
/// 0.005 ≤ f ≤ 0.5 (wavelengths 2–200 m). Treated as one-sided. Outside that range the end
/// segments are extended (docs/track.md §2: an extrapolation, e.g. for the 1 m default band
/// edge). Returned in m²/(1/m).
class ChinaBallastlessSpectrum final : public IrregularitySpectrum {
 public:
  double psd(Component c, double f_per_m) const override;
  std::string name() const override { return "china-ballastless"; }
};

}  // namespace railcosim::dynamics::track
