#include "dynamics_node/core/vehicle/MultibodySystem.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace railcosim::dynamics::vehicle {

using Eigen::Vector3d;

MultibodySystem::MultibodySystem(const contact::WheelRailContact& contact, double speed_mps,
                                 double wheelRadius_m, double contactHalfSpan_m)
    : contact_(contact),
      speed_mps_(speed_mps),
      wheelRadius_m_(wheelRadius_m),
      contactHalfSpan_m_(contactHalfSpan_m) {
  if (!(speed_mps > 0.0)) throw std::invalid_argument("vehicle: speed must be > 0");
}

int MultibodySystem::addCoordinate(double inertia) {
  if (!(inertia > 0.0)) throw std::invalid_argument("vehicle: inertia must be > 0");
  inertia_.push_back(inertia);
  constant_.push_back(0.0);
  force_.assign(inertia_.size(), 0.0);
  return static_cast<int>(inertia_.size()) - 1;
}

int MultibodySystem::addFrame(const AttachmentFrame& frame) {
  frames_.push_back(frame);
  return static_cast<int>(frames_.size()) - 1;
}

void MultibodySystem::addMaxwellDamper(MaxwellDamper e) {
  if (!(e.damping_Ns_m > 0.0 && e.seriesStiffness_N_m > 0.0)) {
    throw std::invalid_argument("vehicle: damper needs damping > 0 and series stiffness > 0");
  }
  e.state = static_cast<int>(maxwell_.size());
  maxwell_.push_back(e);
}

int MultibodySystem::addLoadInput(int frame) {
  loadFrames_.push_back(frame);
  return static_cast<int>(loadFrames_.size()) - 1;
}

void MultibodySystem::setIrregularity(std::shared_ptr<const track::TrackIrregularity> irregularity,
                                      double trackX0_m, double rampStart_m, double rampLength_m) {
  irregularity_ = std::move(irregularity);
  trackX0_m_ = trackX0_m;
  rampStart_m_ = rampStart_m;
  rampLength_m_ = rampLength_m;
  for (RailSample& c : railCache_) c = RailSample{};
}

track::RailIrregularity MultibodySystem::railAt(double xTrack_m) const {
  if (!irregularity_ || xTrack_m <= rampStart_m_) return track::RailIrregularity{};
  track::RailIrregularity r = irregularity_->at(xTrack_m);
  if (xTrack_m < rampStart_m_ + rampLength_m_) {
    const double u = (xTrack_m - rampStart_m_) / rampLength_m_;
    const double w = u * u * (3.0 - 2.0 * u);  // smoothstep: C1 fade-in
    const double dw = 6.0 * u * (1.0 - u) / rampLength_m_;
    r.dzLeft = w * r.dzLeft + dw * r.zLeft_m;
    r.dzRight = w * r.dzRight + dw * r.zRight_m;
    r.dyLeft = w * r.dyLeft + dw * r.yLeft_m;
    r.dyRight = w * r.dyRight + dw * r.yRight_m;
    r.zLeft_m *= w;
    r.zRight_m *= w;
    r.yLeft_m *= w;
    r.yRight_m *= w;
  }
  return r;
}

void MultibodySystem::frameMotion(int frame, const double* x, Vector3d& u, Vector3d& th) const {
  const auto& dof = frames_[static_cast<std::size_t>(frame)].dof;
  for (int i = 0; i < 3; ++i) {
    u[i] = dof[static_cast<std::size_t>(i)] >= 0 ? x[dof[static_cast<std::size_t>(i)]] : 0.0;
    th[i] =
        dof[static_cast<std::size_t>(i + 3)] >= 0 ? x[dof[static_cast<std::size_t>(i + 3)]] : 0.0;
  }
}

void MultibodySystem::pointMotion(const Marker& m, const double* y, Vector3d& d,
                                  Vector3d& v) const {
  Vector3d u, th, ud, thd;
  frameMotion(m.frame, y, u, th);
  frameMotion(m.frame, y + nq(), ud, thd);
  d = u + th.cross(m.offset_m);
  v = ud + thd.cross(m.offset_m);
}

void MultibodySystem::cacheFrames(const double* y) const {
  frameState_.resize(frames_.size());
  for (std::size_t f = 0; f < frames_.size(); ++f) {
    FrameState& st = frameState_[f];
    frameMotion(static_cast<int>(f), y, st.u, st.th);
    frameMotion(static_cast<int>(f), y + nq(), st.ud, st.thd);
  }
}

void MultibodySystem::applyCachedForce(const Marker& m, const Vector3d& force, double* Q) const {
  const FrameState& st = frameState_[static_cast<std::size_t>(m.frame)];
  const Vector3d arm = m.offset_m + st.th.cross(m.offset_m);
  const Vector3d moment = arm.cross(force);
  const auto& dof = frames_[static_cast<std::size_t>(m.frame)].dof;
  for (int i = 0; i < 3; ++i) {
    const int t = dof[static_cast<std::size_t>(i)];
    if (t >= 0) Q[t] += force[i];
    const int r = dof[static_cast<std::size_t>(i + 3)];
    if (r >= 0) Q[r] += moment[i];
  }
}

void MultibodySystem::wheelsetContact(std::size_t w, double t_s, const double* y, double* Q,
                                      WheelRecord* records) const {
  const int n = nq();
  const double* q = y;
  const double* v = y + n;
  const double omega = speed_mps_ / wheelRadius_m_;
  const ContactWheelset& ws = wheelsets_[w];
  const auto& dof = frames_[static_cast<std::size_t>(ws.frame)].dof;
  const int iy = dof[1], iz = dof[2], ir = dof[3], ip = dof[4], iw = dof[5];
  const double xTrack = trackX(ws, t_s);
  const track::RailIrregularity& rail = cachedRail(w, xTrack);
  const double spin = omega + v[ip];
  const Vector3d angular(v[ir] - spin * q[iw], spin, v[iw] + spin * q[ir]);
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    // Flexible track: the rail under this wheel moves (dof y, z of its section frame).
    const int rf = ws.railFrame[static_cast<std::size_t>(side)];
    const int ry = rf >= 0 ? frames_[static_cast<std::size_t>(rf)].dof[1] : -1;
    const int rz = rf >= 0 ? frames_[static_cast<std::size_t>(rf)].dof[2] : -1;
    const double railY = ry >= 0 ? q[ry] : 0.0, railVy = ry >= 0 ? v[ry] : 0.0;
    const double railZ = rz >= 0 ? q[rz] : 0.0, railVz = rz >= 0 ? v[rz] : 0.0;
    contact::WheelPose pose;
    pose.yRel_m = q[iy] - (side == 0 ? rail.yLeft_m : rail.yRight_m) - railY;
    pose.zRel_m = q[iz] - (side == 0 ? rail.zLeft_m : rail.zRight_m) - railZ;
    pose.roll_rad = q[ir];
    pose.speed_mps = speed_mps_;
    // The contact point of a yawed wheel lies at x = −ψ·Y, the library takes it at x = 0:
    // ω × (−ψY, 0, 0) restores its velocity to first order (docs/vehicle.md §4). The creepages
    // are relative to the rail material, which moves with the section's velocity.
    const double yc = sign * contactHalfSpan_m_;
    pose.velocity_mps = Vector3d(speed_mps_, v[iy] - railVy, v[iz] - railVz + spin * q[iw] * yc);
    pose.angularVelocity_rps = angular;
    const contact::WheelForce f =
        contact_.evaluate(side == 0 ? contact::Side::Left : contact::Side::Right, pose);
    Q[iy] += f.force_N.y();
    Q[iz] += f.force_N.z();
    if (ry >= 0) Q[ry] -= f.force_N.y();
    if (rz >= 0) Q[rz] -= f.force_N.z();
    Q[ir] += f.moment_Nm.x();
    Q[ip] += f.moment_Nm.y();
    Q[iw] += f.moment_Nm.z();
    if (records != nullptr) {
      records[2 * w + static_cast<std::size_t>(side)].force = f;
      records[2 * w + static_cast<std::size_t>(side)].x_m = xTrack;
    }
  }
  // Gyroscopic coupling of the spinning wheelset: Ixx φ̈ = … + Iyy Ω ψ̇, Izz ψ̈ = … − Iyy Ω φ̇.
  Q[ir] += ws.spinInertia_kgm2 * spin * v[iw];
  Q[iw] -= ws.spinInertia_kgm2 * spin * v[ir];
}

void MultibodySystem::contactInputs(std::size_t w, std::vector<int>& inputs,
                                    std::vector<int>& outputs) const {
  const ContactWheelset& ws = wheelsets_[w];
  const auto& dof = frames_[static_cast<std::size_t>(ws.frame)].dof;
  const int n = nq();
  outputs = {dof[1], dof[2], dof[3], dof[4], dof[5]};
  // Positions the contact depends on (y, z, roll, yaw; not the cyclic spin angle), all rates.
  inputs = {dof[1],     dof[2],     dof[3],     dof[5],    n + dof[1],
            n + dof[2], n + dof[3], n + dof[4], n + dof[5]};
  for (int rf : ws.railFrame) {
    if (rf < 0) continue;
    for (int c = 1; c <= 2; ++c) {
      const int i = frames_[static_cast<std::size_t>(rf)].dof[static_cast<std::size_t>(c)];
      if (i < 0) continue;
      outputs.push_back(i);
      inputs.push_back(i);
      inputs.push_back(n + i);
    }
  }
}

void MultibodySystem::addContactJacobian(double t_s, const Eigen::VectorXd& y, Eigen::MatrixXd& J,
                                         double sign, double step) const {
  const int n = nq();
  Eigen::VectorXd yp = y;
  std::vector<double> Qp(static_cast<std::size_t>(n), 0.0), Qm(static_cast<std::size_t>(n), 0.0);
  std::vector<int> inputs, outputs;
  for (std::size_t w = 0; w < wheelsets_.size(); ++w) {
    contactInputs(w, inputs, outputs);
    for (int j : inputs) {
      for (int o : outputs) Qp[static_cast<std::size_t>(o)] = Qm[static_cast<std::size_t>(o)] = 0.0;
      yp[j] = y[j] + step;
      wheelsetContact(w, t_s, yp.data(), Qp.data(), nullptr);
      yp[j] = y[j] - step;
      wheelsetContact(w, t_s, yp.data(), Qm.data(), nullptr);
      yp[j] = y[j];
      for (int o : outputs) {
        const std::size_t uo = static_cast<std::size_t>(o);
        J(n + o, j) += sign * (Qp[uo] - Qm[uo]) / (2.0 * step) / inertia_[uo];
      }
    }
  }
}

void MultibodySystem::rhs(double t_s, const double* y, double* ydot, const double* loads,
                          WheelRecord* records) const {
  const int n = nq();
  const double* q = y;
  const double* v = y + n;
  const double* s = y + 2 * n;
  double* Q = force_.data();
  for (int i = 0; i < n; ++i) Q[i] = constant_[static_cast<std::size_t>(i)];

  cacheFrames(y);
  Vector3d da, va, db, vb;
  for (const Bushing& e : bushings_) {
    cachedPointMotion(e.a, da, va);
    cachedPointMotion(e.b, db, vb);
    const Vector3d f =
        e.preload_N - e.stiffness_N_m.cwiseProduct(db - da) - e.damping_Ns_m.cwiseProduct(vb - va);
    applyCachedForce(e.b, f, Q);
    applyCachedForce(e.a, -f, Q);
  }
  for (const MaxwellDamper& e : maxwell_) {
    cachedPointMotion(e.a, da, va);
    cachedPointMotion(e.b, db, vb);
    const double delta = e.axis.dot(db - da);
    const double sk = s[e.state];
    const double f = e.seriesStiffness_N_m * (delta - sk);
    ydot[2 * n + e.state] = f / e.damping_Ns_m;
    applyCachedForce(e.b, -f * e.axis, Q);
    applyCachedForce(e.a, f * e.axis, Q);
  }
  for (const BumpStop& e : bumpStops_) {
    cachedPointMotion(e.a, da, va);
    cachedPointMotion(e.b, db, vb);
    const double delta = e.axis.dot(db - da);
    const double pen = std::fabs(delta) - e.clearance_m;
    if (pen <= 0.0) continue;
    const double f = std::copysign(e.stiffness_N_m * pen + e.cubic_N_m3 * pen * pen * pen, delta);
    applyCachedForce(e.b, -f * e.axis, Q);
    applyCachedForce(e.a, f * e.axis, Q);
  }
  for (const TorsionSpring& e : torsions_) {
    const std::size_t c = static_cast<std::size_t>(e.component);
    const int ia = frames_[static_cast<std::size_t>(e.frameA)].dof[c];
    const int ib = frames_[static_cast<std::size_t>(e.frameB)].dof[c];
    const double ta = ia >= 0 ? q[ia] : 0.0, tb = ib >= 0 ? q[ib] : 0.0;
    const double m = -e.stiffness_Nm_rad * (tb - ta);
    if (ib >= 0) Q[ib] += m;
    if (ia >= 0) Q[ia] -= m;
  }

  // Wheel–rail contact, each wheelset at its own track position.
  for (std::size_t w = 0; w < wheelsets_.size(); ++w) wheelsetContact(w, t_s, y, Q, records);

  if (loads != nullptr) {
    for (std::size_t k = 0; k < loadFrames_.size(); ++k) {
      const auto& dof = frames_[static_cast<std::size_t>(loadFrames_[k])].dof;
      for (std::size_t i = 0; i < 6; ++i) {
        if (dof[i] >= 0) Q[dof[i]] += loads[6 * k + i];
      }
    }
  }

  for (int i = 0; i < n; ++i) {
    ydot[i] = v[i];
    ydot[n + i] = Q[i] / inertia_[static_cast<std::size_t>(i)];
  }
}

}  // namespace railcosim::dynamics::vehicle
