#pragma once

#include "fluid_node/core/FluidSpec.hpp"

namespace railcosim::fluid::core {

/// Cross-section law of the train along its length, with exact integrals so that the
/// finite-volume cell areas and their time derivatives are mutually consistent.
///
/// s is the distance behind the nose tip, s ∈ [0, L]. The area rises over the nose as
/// A_tr·σ(s/L_n) and falls over the tail as A_tr·σ((L − s)/L_t), σ(η) = 3η² − 2η³ (C¹ smooth,
/// zero slope at the tip). The perimeter follows P_tr·√σ (similar cross-sections).
class TrainGeometry {
 public:
  explicit TrainGeometry(const TrainSpec& train);

  double length_m() const { return length_m_; }
  double area_m2() const { return area_m2_; }
  /// Area at s [m²] (0 outside [0, L]).
  double area(double s_m) const;
  /// ∫_0^s a ds' [m³], clamped to [0, L].
  double cumulativeVolume(double s_m) const;
  /// Perimeter at s [m].
  double perimeter(double s_m) const;
  /// Fraction of the nose's area rise lying in s ≤ s_m (0 … 1): weights the nose loss.
  double noseFraction(double s_m) const;
  /// Fraction of the tail's area fall lying in s ≤ s_m (0 … 1).
  double tailFraction(double s_m) const;

 private:
  double area_m2_;
  double perimeter_m_;
  double nose_m_;
  double tail_m_;
  double length_m_;
};

}  // namespace railcosim::fluid::core
