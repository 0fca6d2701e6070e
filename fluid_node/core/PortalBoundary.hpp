#pragma once

#include "fluid_node/core/EulerFlux.hpp"
#include "fluid_node/core/FluidSpec.hpp"

namespace railcosim::fluid::core {

/// Open tunnel end as a characteristic boundary condition.
///
/// Works in the outward frame: v is the velocity out of the tunnel. The outgoing Riemann
/// invariant J = v + 2c/(γ−1) comes from the interior; the outside is still air at p_atm.
/// - Outflow (v ≥ 0): the jet leaves at the pressure of the opening, entropy from the interior.
/// - Inflow (v < 0): total enthalpy of the outside air, static pressure from isentropic
///   acceleration minus the entry loss ζ·½ρv² (Idelchik; references.md "Portal").
/// - Radiation (optional): the opening's pressure is p_atm + Z∞ (q − φ), τ dφ/dt = q − φ, the
///   impedance Z(ω) = ρc·iωτ₁/(1 + iωτ₂) with τ₁ = δ/c, δ = k·a (end correction, a = √(A/π))
///   and τ₂ = a/(4kc), Z∞ = ρc·τ₁/τ₂ = 4k²ρc, τ = τ₂. Its low-frequency limit
///   ρc(ikδ + (ka)²/4) has both the end correction and the radiation resistance (ka)²/4 of an
///   unflanged pipe (Levine & Schwinger 1948, k = 0.6133): |R| and δ within 0.003 and 2 % of
///   theirs for ka ≤ 0.5 (PortalReflectionTest). Steady outflow leaves at p_atm; a steep front
///   reflects with the delay ≈ 2δ/c and loses part of its energy to the open air.
/// - The radiating source is the net volume flux out through the portal plane per tunnel area,
///   q = s·v + q_train with s = A_face/A_t the air's share of the plane and q_train =
///   (1 − s)·(train's outward velocity): while the train passes the portal, the outside air sees
///   the annulus outflow and the train's own volume entering (a sink) or leaving (a source).
///   The end-correction inertia then acts on the air that actually moves outside (without the
///   train's volume the nose entry raised the portal pressure by ≈ ρδ·dv/dt for the nose's
///   passage time: a spurious overshoot of the entry wave, docs/fluid.md §7).
class PortalBoundary {
 public:
  PortalBoundary(const PortalSpec& portal, const Atmosphere& atm, double tunnelArea_m2);

  /// Face state (in the outward frame: u = outward velocity) from the interior state given
  /// in the outward frame, the radiation state φ [m/s], the air's share s of the portal plane
  /// and the train's volume flux q_train [m/s] (both per tunnel area; 1 and 0 without a train).
  Primitive faceState(const Primitive& interiorOutward, double phi_m_s, double airFraction = 1.0,
                      double trainFlux_m_s = 0.0) const;
  /// dφ/dt for the net outward volume flux per tunnel area q = s·v + q_train [m/s²]; 0 when
  /// radiation is off.
  double phiRate(double netOutwardFlux_m_s, double phi_m_s) const;
  /// Radiation time constant τ [s] (0 when off).
  double timeConstant_s() const { return radiation_ ? tau_s_ : 0.0; }

 private:
  double outflowResidual(double v, const Primitive& in, double cIn, double phi, double* dRdv,
                         Primitive* face) const;
  double inflowResidual(double v, const Primitive& in, double cIn, double phi, double* dRdv,
                        Primitive* face) const;

  double gamma_;
  double pAtm_;
  double cAtm_;
  double zeta_;
  bool radiation_;
  double impedance_;  // ρc [Pa s/m], 0 when radiation is off
  double tau_s_;
  // Portal-plane occupancy of the current faceState call (scratch; not part of any state).
  mutable double airFraction_ = 1.0;
  mutable double trainFlux_ = 0.0;
};

}  // namespace railcosim::fluid::core
