#include "fluid_node/core/DefaultCoefficients.hpp"

namespace railcosim::fluid::core {

CarAeroCoefficients defaultCoefficients(std::size_t k, std::size_t n) {
  CarAeroCoefficients c;
  const bool head = k == 0;
  const bool tail = k + 1 == n && n > 1;
  // Open-air drag: paper Table 2, medium mesh (|C_d| 0.086 / 0.064 / 0.074).
  c.drag_open = head ? 0.086 : (tail ? 0.074 : 0.064);
  // Lift: head car downforce, tail car lift ≈ +0.1…0.2 (references.md; Baker 2010 JWEIA 98;
  // paper §4.1: head down, middle small either way, tail up). No published tunnel values for
  // this train: the tunnel uses the same coefficients with the local tunnel dynamic pressure.
  // Middle car: either sign in the paper; a small downforce is taken.
  c.lift_open = head ? -0.06 : (tail ? 0.15 : -0.02);
  c.lift_tunnel = c.lift_open;
  // Lift slope and side-force slope per radian of flow angle: order of magnitude of the
  // crosswind coefficients of high-speed trains at small yaw (Baker 2010; EN 14067-6 data of
  // ICE3-class head cars, dC_Y/dβ ≈ 0.04–0.05 per degree); estimates, not measured values.
  c.lift_slope_per_rad = 0.8;
  c.side_slope_per_rad = head ? 2.5 : (tail ? 1.5 : 1.0);
  // Pose terms: no published derivative for this train; wall proximity in a single-track tunnel
  // attracts the car to the nearer wall (negative aerodynamic stiffness), estimated from the
  // annulus gap (~1.5 m) as ΔC_Y ≈ 1.0 per metre of offset; ground clearance term off.
  c.lift_per_heave_per_m = 0.0;
  c.side_per_offset_per_m = 1.0;
  // Lines of action: head car loads act ahead of the CG, tail car loads behind (nose regions).
  c.pressure_centre_x_m = head ? 4.0 : (tail ? -4.0 : 0.0);
  c.pressure_centre_z_m = 0.3;  // side force slightly above the CG (CG at 1.656 m, Table 1)
  c.drag_height_m = 0.0;
  return c;
}

}  // namespace railcosim::fluid::core
