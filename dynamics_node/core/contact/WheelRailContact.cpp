#include "dynamics_node/core/contact/WheelRailContact.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "dynamics_node/core/contact/LinearCreep.hpp"
#include "dynamics_node/core/contact/ShenHedrickElkins.hpp"

namespace railcosim::dynamics::contact {

WheelRailContact::WheelRailContact(const ContactTable& table, const ContactForceParams& params)
    : table_(table), p_(params), fastsim_(params.fastsimStrips, params.fastsimElements) {
  if (!(p_.friction > 0.0 && p_.friction < 2.0)) {
    throw std::invalid_argument("contact: friction must be in (0, 2)");
  }
}

WheelForce WheelRailContact::evaluate(Side side, const WheelPose& pose) const {
  if (!(pose.speed_mps > 0.0)) throw std::invalid_argument("contact: speed must be > 0");
  std::array<SlotState, ContactTable::kSlots> st;
  table_.lookup(side, pose.yRel_m, pose.roll_rad, st, pose.zRel_m, 0.0, true);
  const int sign = side == Side::Left ? 1 : -1;
  const auto& mat = table_.material();
  WheelForce out;
  for (int k = 0; k < ContactTable::kSlots; ++k) {
    const SlotState& s = st[static_cast<std::size_t>(k)];
    SlotForce& f = out.slot[static_cast<std::size_t>(k)];
    const double gap = s.clearance_m + pose.zRel_m;
    if (gap >= 0.0 || s.weight <= 0.0) continue;
    f.inContact = true;
    f.gamma_rad = s.gamma_rad;
    f.radius_m = s.radius_m;
    const double cosGamma = std::cos(s.gamma_rad), sinGamma = std::sin(s.gamma_rad);
    f.penetration_m = -gap * cosGamma;
    // δ^(3/2) as δ·√δ: a tenth of the cost of pow, within 1 ulp of it.
    f.normal_N = s.weight * s.stiffness * f.penetration_m * std::sqrt(f.penetration_m);
    const double n13 = std::cbrt(f.normal_N);
    f.a_m = s.aCoef * n13;
    f.b_m = s.bCoef * n13;
    // Outward (Y, Z) → track frame: the right side mirrors y.
    f.point_m = Eigen::Vector3d(0.0, sign * s.yContact_m, s.zContact_m);
    const ContactAxes axes = ContactAxes::make(cosGamma, sinGamma, sign);
    f.creepages = Creepage::compute(pose.velocity_mps, pose.angularVelocity_rps, f.point_m, axes,
                                    pose.speed_mps);
    CreepInput in;
    in.a_m = f.a_m;
    in.b_m = f.b_m;
    in.normalLoad_N = f.normal_N;
    in.friction = p_.friction;
    in.shearModulus_Pa = mat.shearModulus_Pa();
    in.poisson = mat.poisson;
    in.xi = f.creepages.xi;
    in.eta = f.creepages.eta;
    in.phi_1pm = f.creepages.phi_1pm;
    switch (p_.model) {
      case CreepModel::Linear:
        f.tangential = LinearCreep::forces(in, s.kalker);
        break;
      case CreepModel::Fastsim:
        f.tangential = fastsim_.forces(in, s.kalker);
        break;
      case CreepModel::ShenHedrickElkins:
        f.tangential = ShenHedrickElkins::forces(in, s.kalker);
        break;
    }
    f.force_N = f.normal_N * axes.n + f.tangential.fx_N * axes.x + f.tangential.fy_N * axes.y;
    out.force_N += f.force_N;
    out.moment_Nm += f.point_m.cross(f.force_N) + f.tangential.mz_Nm * axes.n;
    ++out.contacts;
  }
  return out;
}

}  // namespace railcosim::dynamics::contact
