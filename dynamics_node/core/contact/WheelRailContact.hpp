#pragma once

#include <array>

#include <Eigen/Core>

#include "dynamics_node/core/contact/ContactTable.hpp"
#include "dynamics_node/core/contact/CreepInput.hpp"
#include "dynamics_node/core/contact/Creepage.hpp"
#include "dynamics_node/core/contact/Fastsim.hpp"

namespace railcosim::dynamics::contact {

/// Settings of the wheel–rail force law.
struct ContactForceParams {
  double friction = 0.3;  ///< μ (dry rail ~0.3–0.4)
  CreepModel model = CreepModel::ShenHedrickElkins;
  int fastsimStrips = 12, fastsimElements = 12;  ///< FASTSIM grid when model == Fastsim
};

/// Pose and velocities of a wheelset relative to one rail. Track frame: x along, y left, z up.
struct WheelPose {
  double yRel_m = 0.0;    ///< wheelset lateral displacement minus this rail's lateral offset
  double zRel_m = 0.0;    ///< wheelset centre height above nominal, minus this rail's height
  double roll_rad = 0.0;  ///< wheelset roll relative to the track plane (+ left side up)
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();         ///< wheelset centre
  Eigen::Vector3d angularVelocity_rps = Eigen::Vector3d::Zero();  ///< wheelset
  double speed_mps = 1.0;                                         ///< rolling (train) speed V > 0
};

/// Result of one contact slot.
struct SlotForce {
  bool inContact = false;
  double penetration_m = 0.0;  ///< normal approach δn
  double normal_N = 0.0;
  double a_m = 0.0, b_m = 0.0;
  double gamma_rad = 0.0, radius_m = 0.0;
  Creepages creepages;
  CreepForce tangential;                              ///< contact frame
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  ///< track frame, from the wheelset centre
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();  ///< on the wheel, track frame
};

/// Sum over the slots of one wheel.
struct WheelForce {
  std::array<SlotForce, ContactTable::kSlots> slot;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();    ///< on the wheelset, track frame
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();  ///< about the wheelset centre
  int contacts = 0;
};

/// Wheel–rail force of one wheel for the right-hand side of the vehicle model: table lookup →
/// penetration → Hertz normal force → creepages → creep forces → track-frame force and moment
/// about the wheelset centre. Tread and flange are separate slots, so two-point (flange)
/// contact gives two forces. Normal approach δn = −gap·cos γ (small-penetration approximation).
/// No allocation; the table must outlive this object.
class WheelRailContact {
 public:
  WheelRailContact(const ContactTable& table, const ContactForceParams& params);

  WheelForce evaluate(Side side, const WheelPose& pose) const;

 private:
  const ContactTable& table_;
  ContactForceParams p_;
  Fastsim fastsim_;
};

}  // namespace railcosim::dynamics::contact
