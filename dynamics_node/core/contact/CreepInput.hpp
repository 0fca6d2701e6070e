#pragma once

#include "dynamics_node/core/contact/KalkerCoefficients.hpp"

namespace railcosim::dynamics::contact {

/// One tangential contact problem in the contact frame (docs/contact.md §5): x along the rolling
/// direction, y lateral in the tangent plane, z = x × y along the normal into the wheel.
/// Creepages are of the wheel relative to the rail, divided by the rolling speed V.
struct CreepInput {
  double a_m = 0.0;                 ///< contact semi-axis along x
  double b_m = 0.0;                 ///< contact semi-axis along y
  double normalLoad_N = 0.0;        ///< N ≥ 0
  double friction = 0.3;            ///< Coulomb coefficient μ
  double shearModulus_Pa = 80.8e9;  ///< G
  double poisson = 0.3;             ///< ν (selects the Kalker coefficients)
  double xi = 0.0;                  ///< longitudinal creepage ξ [-]
  double eta = 0.0;                 ///< lateral creepage η [-]
  double phi_1pm = 0.0;             ///< spin creepage φ [1/m]
};

/// Tangential forces on the wheel, in the contact frame.
struct CreepForce {
  double fx_N = 0.0;
  double fy_N = 0.0;
  double mz_Nm = 0.0;  ///< spin moment about the contact normal
};

/// Saturating creep-force law in use.
enum class CreepModel { Linear, Fastsim, ShenHedrickElkins };

}  // namespace railcosim::dynamics::contact
