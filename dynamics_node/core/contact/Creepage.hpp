#pragma once

#include <Eigen/Core>

namespace railcosim::dynamics::contact {

/// Creepages of one contact (Kalker's definition: rigid slip velocity of the wheel relative to
/// the rail, divided by the rolling speed V).
struct Creepages {
  double xi = 0.0;       ///< longitudinal [-]
  double eta = 0.0;      ///< lateral, in the contact tangent plane [-]
  double phi_1pm = 0.0;  ///< spin about the contact normal [1/m]
};

/// Contact frame of a wheel on a straight rail, in the track frame (x along, y left, z up):
/// x_c along the rail, n the normal on the wheel (tilted by the contact angle γ towards the
/// track centre), y_c = n × x_c (points to the left in the tangent plane on both wheels).
struct ContactAxes {
  Eigen::Vector3d x, y, n;
  /// sideSign: +1 left wheel, −1 right wheel.
  static ContactAxes make(double gamma_rad, int sideSign);
  /// The same from cos γ and sin γ (a caller that needs them too computes them once).
  static ContactAxes make(double cosGamma, double sinGamma, int sideSign);
};

/// Creepages from the wheelset kinematics (docs/contact.md §5), exact for rigid bodies on a
/// rigid, stationary, straight rail: v_p = v + ω × r, ξ = v_p·x_c/V, η = v_p·y_c/V,
/// φ = ω·n/V. All vectors in the track frame: v the wheelset centre velocity, ω its angular
/// velocity (rolling forward at speed V gives ω_y ≈ +V/r0; yaw ψ tilts it to (−Ω sinψ, Ω cosψ,
/// ψ̇)), r the contact point relative to the wheelset centre.
class Creepage {
 public:
  static Creepages compute(const Eigen::Vector3d& velocity_mps,
                           const Eigen::Vector3d& angularVelocity_rps,
                           const Eigen::Vector3d& contactOffset_m, const ContactAxes& axes,
                           double speed_mps);
};

}  // namespace railcosim::dynamics::contact
