#include "fluid_node/core/CarLoadModel.hpp"

#include <cmath>

namespace railcosim::fluid::core {

CarLoadModel::CarLoadModel(const CarAeroCoefficients& coefficients, double referenceArea_m2)
    : c_(coefficients), area_m2_(referenceArea_m2) {}

CarLoadModel::Forces CarLoadModel::quasiSteady(const CarFlowSample& flow, double trainSpeed,
                                               double airDensity,
                                               const railcosim::core::BodyMotion& motion) const {
  const double w = flow.inside_fraction;
  const double xDot = motion.vel[0];
  const double speedOpen = trainSpeed + xDot;
  const double speed = w * (flow.relative_speed_m_s + xDot) + (1.0 - w) * speedOpen;
  const double rho = w * flow.density_kg_m3 + (1.0 - w) * airDensity;
  const double q = 0.5 * rho * speed * speed;
  const double qOpen = 0.5 * airDensity * speedOpen * speedOpen;

  Forces f;
  f.dynamic_pressure_pa = q;
  f.air_speed_m_s = speed;
  f.fx = flow.pressure_force_x_n + flow.friction_force_x_n -
         (1.0 - w) * qOpen * area_m2_ * c_.drag_open;
  if (std::fabs(speed) < 1e-9) return f;  // no air speed: no angles, no lift

  const auto& pos = motion.pos;
  const auto& vel = motion.vel;
  const double zDotCp = vel[2] - c_.pressure_centre_x_m * vel[4];
  const double yDotCp = vel[1] + c_.pressure_centre_x_m * vel[5] - c_.pressure_centre_z_m * vel[3];
  const double alpha = -pos[4] - zDotCp / speed;
  const double beta = pos[5] - yDotCp / speed;
  const double lift = w * c_.lift_tunnel + (1.0 - w) * c_.lift_open;
  const double side = w * c_.side_tunnel + (1.0 - w) * c_.side_open;
  const double qa = q * area_m2_;
  const double drag = std::fabs(f.fx);
  f.fz = qa * (lift + c_.lift_slope_per_rad * alpha + c_.lift_per_heave_per_m * pos[2]) -
         drag * zDotCp / speed;
  f.fy = qa * (side + c_.side_slope_per_rad * beta + w * c_.side_per_offset_per_m * pos[1]) -
         drag * yDotCp / speed;
  return f;
}

railcosim::core::BodyLoad CarLoadModel::assemble(double fx, double fy, double fz) const {
  railcosim::core::BodyLoad load;
  load.force = {fx, fy, fz};
  load.moment = {-c_.pressure_centre_z_m * fy, -c_.pressure_centre_x_m * fz + c_.drag_height_m * fx,
                 c_.pressure_centre_x_m * fy};
  return load;
}

}  // namespace railcosim::fluid::core
