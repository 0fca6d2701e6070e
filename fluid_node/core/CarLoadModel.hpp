#pragma once

#include "common/core/BodyMotion.hpp"
#include "fluid_node/core/FluidSpec.hpp"
#include "fluid_node/core/TunnelFlowSolver.hpp"

namespace railcosim::fluid::core {

/// Quasi-steady aerodynamic loads of one car (design §5; Baker 2010, "The flow around high speed
/// trains", JWEIA 98: F = ½ρV²A·C(angles)). Track frame: x forward, y left, z up.
///
/// - Air speed relative to the car: V = w·(U − ū) + (1 − w)·U + ẋ, with ū the mean tunnel air
///   velocity along the part of the car inside the tunnel and w that part's length fraction;
///   q = ½ρV². The same w blends tunnel and open-air coefficients across a portal.
/// - Drag F_x: inside the tunnel from the quasi-1D solution (pressure on the car's area changes
///   and cut faces, skin friction, nose/tail loss), outside −(1 − w)·q·A·C_D,open.
/// - Effective flow angles at the centre of pressure (x_cp ahead of, z_cp above the CG):
///   α = −θ − ż_cp/V, β = ψ − ẏ_cp/V with ż_cp = ż − x_cp·θ̇, ẏ_cp = ẏ + x_cp·ψ̇ − z_cp·φ̇.
/// - Lift   F_z = qA(C_L + C_L,α·α + C_L,z·z) − |F_x|·ż_cp/V  (drag tilted with the relative wind)
///   Side   F_y = qA(C_Y + C_Y,β·β + w·C_Y,y·y) − |F_x|·ẏ_cp/V
///   so that ż gives the damping c = ½ρAV(C_L,α + C_D) (references.md, quasi-steady loads).
/// - Moments about the CG from the forces at their lines of action:
///   M_x = −z_cp·F_y, M_y = −x_cp·F_z + z_D·F_x, M_z = x_cp·F_y.
class CarLoadModel {
 public:
  CarLoadModel(const CarAeroCoefficients& coefficients, double referenceArea_m2);

  /// Quasi-steady forces [N] (x, y, z) before the admittance lag.
  struct Forces {
    double fx = 0.0, fy = 0.0, fz = 0.0;
    double dynamic_pressure_pa = 0.0;
    double air_speed_m_s = 0.0;
  };
  Forces quasiSteady(const CarFlowSample& flow, double trainSpeed_m_s, double airDensity_kg_m3,
                     const railcosim::core::BodyMotion& motion) const;
  /// Load on the car from the (lagged) forces: moments about the CG.
  railcosim::core::BodyLoad assemble(double fx, double fy, double fz) const;

  const CarAeroCoefficients& coefficients() const { return c_; }

 private:
  CarAeroCoefficients c_;
  double area_m2_;
};

}  // namespace railcosim::fluid::core
