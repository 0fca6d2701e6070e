#pragma once

#include <vector>

#include "fluid_node/core/FluidSpec.hpp"

namespace railcosim::fluid::core {

/// The train's area law as the tunnel air feels it while the nose or the tail passes a portal:
/// Howe's three-dimensional entry in a quasi-1D tunnel (docs/fluid.md §1 "Portal entry").
///
/// Howe (1998, Proc. R. Soc. Lond. A 454; Howe et al. 2000, J. Fluid Mech. 425): the compression
/// wave is p ∝ ∫ a'(x_nose − y) ∂φ*/∂y dy, φ* the potential of the portal (→ y + ℓ' inside, → 0
/// outside). A step ∂φ*/∂y (the 1D tunnel) gives p ∝ a(x_nose); the portal's φ* gives the smeared
/// law a_e = a ⋆ K, K = ∂²φ*/∂y². K here is the density of ½(1 + z/√(z² + R²)), R = √(A_t/π),
/// centred on the train section, truncated at |z| ≤ 6R and renormalised.
///
/// The nose (tail) region of the law is the blend F + λ(F ⋆ K − F) of its area fraction F and
/// the smeared one, λ = 1 while that end is within max(L_n, L_t) + 6R of a portal, falling
/// smoothly to 0 over the next 10R. λ changes only while the whole smeared end is inside the
/// tunnel, so the train's volume in the tunnel never changes by it (a change would act as an
/// interior volume source, 1/M times more efficient than the entry itself). s is the distance
/// behind the nose tip [m]; x the position along the tunnel [m].
class PortalEntryGeometry {
 public:
  /// The blend factors of the nose and tail regions at one time, and their rates [1/s].
  struct Blend {
    double nose = 0.0, tail = 0.0;
    double nose_rate = 0.0, tail_rate = 0.0;
  };

  PortalEntryGeometry(const TrainSpec& train, double tunnel_area_m2, double tunnel_length_m);

  double radius_m() const { return radius_; }
  /// Half-width of the kernel's support [m]: the law vanishes for s < −support, s > L + support.
  double support_m() const { return support_; }
  /// Distance from a portal within which an end is fully smeared [m].
  double fullDepth_m() const { return full_; }
  /// Length over which the smearing fades beyond fullDepth [m].
  double fadeLength_m() const { return fade_; }
  /// λ of the nose and the tail with the nose tip at noseX, moving at speed [m/s].
  Blend blend(double noseX_m, double speed_m_s) const;
  /// Area at s [m²].
  double area(double s_m, const Blend& b) const;
  /// ∫_{−∞}^s a ds' [m³].
  double cumulativeVolume(double s_m, const Blend& b) const;
  /// ∂/∂t of cumulativeVolume(s) through the blend rates at fixed s [m³/s].
  double reshapeRate(double s_m, const Blend& b) const;
  /// Perimeter P_tr·√(a/A_tr) [m].
  double perimeter(double s_m, const Blend& b) const;
  /// Fraction of the nose's area rise lying at s' ≤ s (0 … 1).
  double noseFraction(double s_m, const Blend& b) const;
  /// Fraction of the tail's area fall lying at s' ≤ s (0 … 1).
  double tailFraction(double s_m, const Blend& b) const;
  /// How far ahead of its tip the smeared nose is felt in a tunnel of this area: the kernel's
  /// support [m]. A run must start the nose at least this far outside.
  static double lead_m(double tunnel_area_m2);
  /// ∂φ*/∂z of the unflanged portal, z from its image point (y + ℓ') [-].
  static double potentialSlope(double z_m, double radius_m);

 private:
  /// One end's rise: the smoothstep F(s) = σ((s − s0)/ℓ) and its smeared F ⋆ K, tabulated on
  /// [s0 − Z, s0 + ℓ + Z] with the exact integral of the piecewise-linear interpolant.
  struct Rise {
    double start = 0.0, length = 1.0;
    double t0 = 0.0, h = 1.0;
    std::vector<double> value, integral;
    double plain(double s) const;
    double plainIntegral(double s) const;
    double smeared(double s) const;
    double smearedIntegral(double s) const;
  };
  Rise tabulate(double start, double length) const;
  double kernelCdf(double z) const;
  /// λ(d) and dλ/dd for an end at distance d from the nearest portal.
  void factor(double d, double* lambda, double* slope) const;

  double area_m2_;
  double perimeter_m_;
  double train_length_m_;
  double radius_;
  double support_;
  double full_;
  double fade_;
  double tunnel_length_m_;
  Rise nose_;
  Rise tail_;
};

}  // namespace railcosim::fluid::core
