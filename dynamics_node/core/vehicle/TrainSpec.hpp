#pragma once

#include <string>
#include <vector>

#include "dynamics_node/core/contact/CreepInput.hpp"
#include "dynamics_node/core/vehicle/TrackSpec.hpp"
#include "dynamics_node/core/vehicle/VehicleParams.hpp"

namespace railcosim::dynamics::vehicle {

/// One car of the train, head first.
struct CarSpec {
  std::string name;
  double length_m = 25.0;  ///< over the couplers; CG spacing = mean of neighbouring lengths
};

/// Wheel–rail pair and force law (design §5; docs/contact.md).
struct WheelRailSpec {
  std::string wheelProfile = "s1002";
  std::string railProfile = "60e1";
  double gauge_mm = 1435.0;
  double flangeBack_mm = 1353.0;         ///< paper Table 1
  double r0_mm = 460.0;                  ///< paper Table 1: rolling-circle diameter 0.92 m
  double inclination_rad = 0.024994793;  ///< atan(1/40)
  double friction = 0.3;
  contact::CreepModel creepModel = contact::CreepModel::ShenHedrickElkins;
};

/// Everything the vehicle–track model needs besides the irregularity (docs/vehicle.md).
struct TrainSpec {
  double speed_mps = 100.0;
  std::vector<CarSpec> cars;
  VehicleParams vehicle;
  WheelRailSpec wheelRail;
  TrackSpec track;
  double gravity_m_s2 = 9.81;
  double headTrackX0_m = 0.0;  ///< track x of the head-car CG at t = 0
};

}  // namespace railcosim::dynamics::vehicle
