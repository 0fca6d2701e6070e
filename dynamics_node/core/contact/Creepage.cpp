#include "dynamics_node/core/contact/Creepage.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace railcosim::dynamics::contact {

ContactAxes ContactAxes::make(double gamma, int sideSign) {
  return make(std::cos(gamma), std::sin(gamma), sideSign);
}

ContactAxes ContactAxes::make(double c, double s, int sideSign) {
  ContactAxes a;
  a.x = Eigen::Vector3d(1.0, 0.0, 0.0);
  a.n = Eigen::Vector3d(0.0, -sideSign * s, c);
  a.y = a.n.cross(a.x);
  return a;
}

Creepages Creepage::compute(const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                            const Eigen::Vector3d& r, const ContactAxes& axes, double V) {
  // v + ω × r per component: Eigen's cross() temporary would be reloaded packed from the stack
  // (a store-forwarding stall; docs/performance.md §6); same bits.
  const Eigen::Vector3d vp(v.x() + (w.y() * r.z() - w.z() * r.y()),
                           v.y() + (w.z() * r.x() - w.x() * r.z()),
                           v.z() + (w.x() * r.y() - w.y() * r.x()));
  return {vp.dot(axes.x) / V, vp.dot(axes.y) / V, w.dot(axes.n) / V};
}

}  // namespace railcosim::dynamics::contact
