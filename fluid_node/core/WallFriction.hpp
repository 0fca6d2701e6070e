#pragma once

namespace railcosim::fluid::core {

/// Darcy friction factor λ of a rough wall in the fully rough regime (Nikuradse; Colebrook
/// 1939 for Re → ∞): 1/√λ = −2 log10(ε / (3.7 D_h)). Tunnel Reynolds numbers are 1e7–1e8,
/// where λ no longer depends on Re. Wall shear τ = (λ/8) ρ u|u|.
double fullyRoughDarcyFactor(double roughness_m, double hydraulicDiameter_m);

}  // namespace railcosim::fluid::core
