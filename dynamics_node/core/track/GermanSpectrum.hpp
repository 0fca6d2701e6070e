#pragma once

#include "dynamics_node/core/track/IrregularitySpectrum.hpp"

namespace railcosim::dynamics::track {

/// German high-speed track spectra (low and high disturbance), references.md: Ω [rad/m],
///   Sv = Av Ωc² / ((Ω² + Ωr²)(Ω² + Ωc²)), Sa the same with Aa,
///   Sc = Av b⁻² Ωc² Ω² / ((Ω² + Ωr²)(Ω² + Ωc²)(Ω² + Ωs²)), Sg = Ag Ωc² Ω² / (same),
/// Ωc = 0.8246, Ωr = 0.0206, Ωs = 0.4380, b = 0.75 m. Treated as one-sided in Ω; converted to
/// f [1/m] by S_f(f) = 2π S_Ω(2πf). Sc is the spectrum of the cross-level angle (rad); it is
/// returned as the height difference z_left − z_right = 2b·angle, i.e. times (2b)²
/// (docs/track.md §2 states this reading).
class GermanSpectrum final : public IrregularitySpectrum {
 public:
  enum class Level { Low, High };
  explicit GermanSpectrum(Level level);

  double psd(Component c, double f_per_m) const override;
  std::string name() const override { return level_ == Level::Low ? "german-low" : "german-high"; }

  /// Spectrum in its published form, per rad/m (cross-level as angle).
  double psdOmega(Component c, double omega_rad_per_m) const;

 private:
  Level level_;
  double av_, aa_, ag_;
};

}  // namespace railcosim::dynamics::track
