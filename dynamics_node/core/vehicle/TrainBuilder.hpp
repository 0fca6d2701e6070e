#pragma once

#include <memory>
#include <optional>

#include "dynamics_node/core/contact/WheelRailContact.hpp"
#include "dynamics_node/core/track/MovingTrackSection.hpp"
#include "dynamics_node/core/vehicle/MultibodySystem.hpp"
#include "dynamics_node/core/vehicle/TrainLayout.hpp"
#include "dynamics_node/core/vehicle/TrainSpec.hpp"

namespace railcosim::dynamics::vehicle {

/// Assembles the N-car train of docs/vehicle.md §3 into a MultibodySystem: per car a car body,
/// two bogie frames, four wheelsets (5 DOF: y, z, roll, spin, yaw) and eight axle boxes (pitch);
/// primary springs, rotary-arm joints and vertical dampers per axle box; air springs, vertical,
/// lateral and anti-yaw dampers, bump stop and anti-roll bar per bogie; coupler and windshield
/// dampers per gap. Preloads make the nominal configuration (zero coordinates) carry the static
/// weights of car body and bogies; EquilibriumSolver then finds the exact static state.
/// Train frame: x along the track from the head-car CG (rear cars at negative x), y left, z up
/// from the top of rail.
class TrainBuilder {
 public:
  static std::unique_ptr<MultibodySystem> build(const TrainSpec& spec,
                                                const contact::WheelRailContact& contact,
                                                TrainLayout& layout);

 private:
  // One build in progress. The add steps run in the order of the coordinates and elements (the
  // numbering of the system's state depends on it).
  TrainBuilder(const TrainSpec& spec, const contact::WheelRailContact& contact);
  void addTrackGround();
  TrainLayout::Car addCar(double xCar);
  void addCoupling(int aheadBody, int body, double xEnd);
  void addBogie(TrainLayout::Car& car, int bi, double xB);
  void addWheelset(TrainLayout::Car& car, std::size_t index, int bogie, double xB, double xW);
  void addTrackSection(TrainLayout::Car& car, std::size_t index, double xW,
                       ContactWheelset& contactWs);
  void addAxleBox(const AttachmentFrame& wf, int bogie, double xW, double inward, double s);
  void addSecondary(int body, int bogie, double xB);

  const TrainSpec& spec_;
  const VehicleParams& p_;
  const double g_;              ///< [m/s²]
  const double r0_;             ///< nominal wheel radius [m]
  const double wsMass_;         ///< wheelset with its axle boxes [kg]
  const double airSpringLoad_;  ///< static load of one air spring [N]
  const double primaryLoad_;    ///< static load of one primary spring [N]
  std::unique_ptr<MultibodySystem> sys_;
  std::optional<track::MovingTrackSection> section_;  ///< slab track only
  int ground_ = -1;                                   ///< frame of the slab supports
};

}  // namespace railcosim::dynamics::vehicle
