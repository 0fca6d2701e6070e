#pragma once

namespace railcosim::fluid::core {

/// Primitive state of the 1D Euler equations.
struct Primitive {
  double rho = 0.0;  ///< [kg/m³]
  double u = 0.0;    ///< [m/s] along +x
  double p = 0.0;    ///< [Pa] absolute
};

/// Flux of (ρ, ρu, E) per unit flow area.
struct Flux {
  double mass = 0.0;
  double momentum = 0.0;
  double energy = 0.0;
};

/// Physical Euler flux of a state.
Flux physicalFlux(const Primitive& w, double gamma);

/// HLLC approximate Riemann flux (Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics,
/// 3rd ed., §10.4, wave speeds of Davis/Einfeldt type §10.5). Written so that two equal states at
/// rest give exactly (0, p, 0), which the well-balanced treatment relies on.
Flux hllcFlux(const Primitive& left, const Primitive& right, double gamma);

/// Pressure of the HLLC star region for a solid wall (right state = mirror of left).
double wallPressure(const Primitive& inner, double gamma);

}  // namespace railcosim::fluid::core
