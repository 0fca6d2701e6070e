#pragma once

#include <array>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "dynamics_node/core/contact/WheelRailContact.hpp"
#include "dynamics_node/core/track/TrackIrregularity.hpp"
#include "dynamics_node/core/vehicle/AttachmentFrame.hpp"
#include "dynamics_node/core/vehicle/BumpStop.hpp"
#include "dynamics_node/core/vehicle/Bushing.hpp"
#include "dynamics_node/core/vehicle/MaxwellDamper.hpp"
#include "dynamics_node/core/vehicle/TorsionSpring.hpp"

namespace railcosim::dynamics::vehicle {

/// A wheelset in contact with the track: its frame (origin at the wheelset centre, dof map
/// x, y, z, roll, spin, yaw) and its nominal longitudinal position in the train frame.
struct ContactWheelset {
  int frame = -1;
  double x_m = 0.0;               ///< nominal x in the train frame (head car CG = 0)
  double spinInertia_kgm2 = 0.0;  ///< for the gyroscopic roll–yaw coupling
  /// Frame of the track section under the left and right wheel (dof y, z: the rail's lateral
  /// and vertical displacement, track frame); −1: rigid rail.
  std::array<int, 2> railFrame{{-1, -1}};
};

/// An external load input (aerodynamic load on a car body) at a frame origin, track frame.
struct LoadInput {
  int frame = -1;
};

/// Contact force on one wheel, kept by rhs() when asked (channels).
struct WheelRecord {
  contact::WheelForce force;
  double x_m = 0.0;  ///< track position of the wheelset
};

/// Small-motion multibody system of rigid bodies on a straight track with prescribed
/// longitudinal motion at speed V (docs/vehicle.md §2):
///   q̇ = v,  M v̇ = Q_elements(q, v, s) + Q_contact(q, v, t) + Q_gravity + Q_gyro(v) + Q_loads(t),
///   ṡ = (k_s/c)(δ(q) − s)  for every Maxwell damper.
/// State y = [q (nq), v (nq), s (ns)]. M is diagonal (every coordinate is a CG translation or a
/// principal rotation). Point kinematics are first order in the rotations (d = u + θ × r), the
/// moment of a force uses the displaced arm (r + θ × r) × F so that preloads give the correct
/// geometric (gravity) stiffness. Wheel–rail forces come from the contact library with each
/// wheelset's own irregularity at x_track = x0 + x_m + V t; on a flexible track the rail
/// displacement of the section under the wheel adds to it (position and velocity), and the rail
/// gets the opposite contact force (docs/track.md §8).
///
/// Build it with addCoordinate/addFrame/add*, then finalise(); rhs() allocates nothing.
class MultibodySystem {
 public:
  /// wheelRadius_m: nominal rolling radius r0 (spin Ω = V/r0); contactHalfSpan_m: lateral
  /// half-span of the nominal contact points (yaw correction of the contact-point velocity).
  MultibodySystem(const contact::WheelRailContact& contact, double speed_mps, double wheelRadius_m,
                  double contactHalfSpan_m);

  /// A generalised coordinate with its inertia (mass or moment of inertia). Returns its index.
  int addCoordinate(double inertia);
  int addFrame(const AttachmentFrame& frame);
  void addBushing(const Bushing& e) { bushings_.push_back(e); }
  /// Assigns the internal state index.
  void addMaxwellDamper(MaxwellDamper e);
  void addBumpStop(const BumpStop& e) { bumpStops_.push_back(e); }
  void addTorsionSpring(const TorsionSpring& e) { torsions_.push_back(e); }
  void addWheelset(const ContactWheelset& w) {
    wheelsets_.push_back(w);
    railCache_.emplace_back();
  }
  /// Constant generalised force (gravity, dead loads) on a coordinate.
  void addConstantForce(int coordinate, double force) { constant_[coordinate] += force; }
  /// Registers an external load input; returns its index in the loads array of rhs().
  int addLoadInput(int frame);
  /// Coordinates that are cyclic (wheelset spin angle: no force depends on it).
  void markCyclic(int coordinate) { cyclic_.push_back(coordinate); }

  /// Irregularity of the track; trackX0_m: track x of the train-frame origin at t = 0. The
  /// irregularity is faded in with a smoothstep from rampStart_m over rampLength_m (track x), so
  /// a train that starts behind rampStart_m starts in its ideal-track equilibrium.
  void setIrregularity(std::shared_ptr<const track::TrackIrregularity> irregularity,
                       double trackX0_m, double rampStart_m = -1e300, double rampLength_m = 0.0);
  void setSpeed(double speed_mps) { speed_mps_ = speed_mps; }

  int nq() const { return static_cast<int>(inertia_.size()); }
  int ns() const { return static_cast<int>(maxwell_.size()); }
  int stateSize() const { return 2 * nq() + ns(); }
  double speed_mps() const { return speed_mps_; }
  const std::vector<int>& cyclic() const { return cyclic_; }
  const std::vector<ContactWheelset>& wheelsets() const { return wheelsets_; }
  const std::vector<AttachmentFrame>& frames() const { return frames_; }
  const std::vector<MaxwellDamper>& maxwellDampers() const { return maxwell_; }
  const std::vector<double>& inertia() const { return inertia_; }
  int loadInputs() const { return static_cast<int>(loadFrames_.size()); }

  /// Right-hand side. loads: per load input force (3) and moment (3) in the track frame, may be
  /// null (no loads). records: if not null, 2 per wheelset (left, right) are filled.
  void rhs(double t_s, const double* y, double* ydot, const double* loads,
           WheelRecord* records = nullptr) const;

  /// Adds sign × the wheel–rail contact part of ∂rhs/∂y at (t, y) to J (central differences
  /// with `step` over the few states each wheelset's contact depends on: its pose and rates and
  /// those of the rails under it; 2 contact evaluations per such state). The rest of the model
  /// is linear but for the bump stops, so J_eq − contact(eq) + contact(y) re-linearises it
  /// at a fraction of the cost of a full FdJacobian (TrainDynamicsModel::advance).
  void addContactJacobian(double t_s, const Eigen::VectorXd& y, Eigen::MatrixXd& J, double sign,
                          double step = 1e-6) const;

  /// Displacement and velocity of a marker point (track frame, from its nominal position).
  void pointMotion(const Marker& m, const double* y, Eigen::Vector3d& d, Eigen::Vector3d& v) const;
  /// Rail irregularity at a track position (zero without irregularity).
  track::RailIrregularity railAt(double xTrack_m) const;
  double trackX(const ContactWheelset& w, double t_s) const {
    return trackX0_m_ + w.x_m + speed_mps_ * t_s;
  }

 private:
  void frameMotion(int frame, const double* x, Eigen::Vector3d& u, Eigen::Vector3d& th) const;
  /// Contact forces (and the gyroscopic terms) of wheelset w added to Q.
  void wheelsetContact(std::size_t w, double t_s, const double* y, double* Q,
                       WheelRecord* records) const;
  /// States the contact of wheelset w depends on, and the coordinates it acts on.
  void contactInputs(std::size_t w, std::vector<int>& inputs, std::vector<int>& outputs) const;

  const contact::WheelRailContact& contact_;
  double speed_mps_;
  double wheelRadius_m_;
  double contactHalfSpan_m_;
  std::vector<double> inertia_;
  std::vector<double> constant_;
  std::vector<int> cyclic_;
  std::vector<AttachmentFrame> frames_;
  std::vector<Bushing> bushings_;
  std::vector<MaxwellDamper> maxwell_;
  std::vector<BumpStop> bumpStops_;
  std::vector<TorsionSpring> torsions_;
  std::vector<ContactWheelset> wheelsets_;
  std::vector<int> loadFrames_;
  std::shared_ptr<const track::TrackIrregularity> irregularity_;
  double trackX0_m_ = 0.0;
  double rampStart_m_ = -1e300, rampLength_m_ = 0.0;
  mutable std::vector<double> force_;  // generalised forces, scratch of rhs()
  struct FrameState {
    Eigen::Vector3d u, th, ud, thd;  // displacement, rotation and their rates
  };
  mutable std::vector<FrameState> frameState_;  // per frame, scratch of rhs()
  /// railAt() at the last track position of each wheelset: the Newton iterations of a stage
  /// evaluate the right-hand side at the same time, so most calls repeat the last position.
  struct RailSample {
    double xTrack_m = std::numeric_limits<double>::quiet_NaN();  // NaN: empty
    track::RailIrregularity rail;
  };
  mutable std::vector<RailSample> railCache_;
  const track::RailIrregularity& cachedRail(std::size_t w, double xTrack_m) const {
    RailSample& c = railCache_[w];
    if (!(c.xTrack_m == xTrack_m)) {
      c.rail = railAt(xTrack_m);
      c.xTrack_m = xTrack_m;
    }
    return c.rail;
  }
  void cacheFrames(const double* y) const;
  /// d = u + θ × r, v = u̇ + θ̇ × r. Written out per component: Eigen's cross() returns a
  /// temporary that the packed sum reloads from the stack (a store-forwarding stall); same bits.
  void cachedPointMotion(const Marker& m, Eigen::Vector3d& d, Eigen::Vector3d& v) const {
    const FrameState& f = frameState_[static_cast<std::size_t>(m.frame)];
    const Eigen::Vector3d& r = m.offset_m;
    d = Eigen::Vector3d(f.u.x() + (f.th.y() * r.z() - f.th.z() * r.y()),
                        f.u.y() + (f.th.z() * r.x() - f.th.x() * r.z()),
                        f.u.z() + (f.th.x() * r.y() - f.th.y() * r.x()));
    v = Eigen::Vector3d(f.ud.x() + (f.thd.y() * r.z() - f.thd.z() * r.y()),
                        f.ud.y() + (f.thd.z() * r.x() - f.thd.x() * r.z()),
                        f.ud.z() + (f.thd.x() * r.y() - f.thd.y() * r.x()));
  }
  void applyCachedForce(const Marker& m, const Eigen::Vector3d& force, double* Q) const;
};

}  // namespace railcosim::dynamics::vehicle
