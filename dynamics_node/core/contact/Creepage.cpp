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
  const Eigen::Vector3d vp = v + w.cross(r);
  return {vp.dot(axes.x) / V, vp.dot(axes.y) / V, w.dot(axes.n) / V};
}

}  // namespace railcosim::dynamics::contact
