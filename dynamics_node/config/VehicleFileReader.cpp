#include "dynamics_node/config/VehicleFileReader.hpp"

#include "common/config/CaseDocument.hpp"

namespace railcosim::dynamics::config {
namespace {

using railcosim::config::Bounds;
using railcosim::config::ConfigNode;

vehicle::BodyInertia readBody(const ConfigNode& n, bool withCg, const char* pitchKey) {
  vehicle::BodyInertia b;
  b.mass_kg = n.getDouble("mass_kg", Bounds::aboveUpTo(0.0, 2e5));
  b.ixx_kgm2 = n.getDouble("roll_inertia_kgm2", Bounds::aboveUpTo(0.0, 1e8));
  b.iyy_kgm2 = n.getDouble(pitchKey, Bounds::aboveUpTo(0.0, 1e8));
  b.izz_kgm2 = n.getDouble("yaw_inertia_kgm2", Bounds::aboveUpTo(0.0, 1e8));
  if (withCg) b.cgHeight_m = n.getDouble("cg_height_m", Bounds::aboveUpTo(0.0, 5.0));
  n.finish();
  return b;
}

Eigen::Vector3d vec3(const ConfigNode& n, const std::string& key, const Bounds& b) {
  const std::vector<double> v = n.getDoubleList(key, b, 3, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

vehicle::SeriesDamper damper(const ConfigNode& parent, const std::string& key) {
  const ConfigNode n = parent.child(key);
  vehicle::SeriesDamper d;
  d.damping_Ns_m = n.getDouble("damping_ns_m", Bounds::aboveUpTo(0.0, 1e8));
  d.seriesStiffness_N_m = n.getDouble("series_stiffness_n_m", Bounds::aboveUpTo(0.0, 1e11));
  n.finish();
  return d;
}

}  // namespace

vehicle::VehicleParams VehicleFileReader::read(const std::string& path) {
  return read(railcosim::config::CaseDocument::fromFile(path, "vehicle file").root());
}

vehicle::VehicleParams VehicleFileReader::read(const ConfigNode& root) {
  vehicle::VehicleParams p;
  const Bounds len = Bounds::between(0.0, 20.0);
  const Bounds stiff = Bounds::between(0.0, 1e11);
  const Bounds damp = Bounds::between(0.0, 1e8);
  p.carBody = readBody(root.child("car_body"), true, "pitch_inertia_kgm2");
  p.bogie = readBody(root.child("bogie"), true, "pitch_inertia_kgm2");
  p.wheelset = readBody(root.child("wheelset"), false, "spin_inertia_kgm2");
  {
    const ConfigNode n = root.child("axle_box");
    p.axleBoxMass_kg = n.getDouble("mass_kg", Bounds::between(0.0, 1000.0));
    p.axleBoxPitchInertia_kgm2 = n.getDouble("pitch_inertia_kgm2", Bounds::aboveUpTo(0.0, 1000.0));
    n.finish();
  }
  {
    const ConfigNode n = root.child("layout");
    p.bogieSemiSpacing_m = n.getDouble("bogie_semi_spacing_m", Bounds::aboveUpTo(0.5, 20.0));
    p.semiWheelbase_m = n.getDouble("semi_wheelbase_m", Bounds::aboveUpTo(0.3, 3.0));
    p.primaryHalfSpan_m = n.getDouble("primary_half_span_m", Bounds::aboveUpTo(0.2, 2.0));
    p.primaryHeight_m = n.getDouble("primary_height_m", len);
    p.armLength_m = n.getDouble("rotary_arm_length_m", Bounds::aboveUpTo(0.0, 1.2));
    p.primaryDamperOffset_m = n.getDouble("primary_damper_offset_m", Bounds::between(-1.0, 1.0));
    p.secondaryHalfSpan_m = n.getDouble("secondary_half_span_m", Bounds::aboveUpTo(0.2, 2.0));
    p.secondaryHeight_m = n.getDouble("secondary_height_m", len);
    p.secondaryDamperHalfSpan_m =
        n.getDouble("secondary_damper_half_span_m", Bounds::between(0.0, 2.0));
    p.lateralDamperHeight_m = n.getDouble("lateral_damper_height_m", len);
    p.lateralDampersPerBogie = static_cast<int>(n.getInt("lateral_dampers_per_bogie", 0, 4));
    p.antiYawHalfSpan_m = n.getDouble("anti_yaw_half_span_m", Bounds::between(0.0, 2.0));
    p.antiYawHeight_m = n.getDouble("anti_yaw_height_m", len);
    p.bumpStopHeight_m = n.getDouble("bump_stop_height_m", len);
    p.floorHeight_m = n.getDouble("floor_height_m", len);
    p.floorInset_m = n.getDouble("floor_inset_m", Bounds::between(0.0, 5.0));
    n.finish();
    if (p.semiWheelbase_m >= p.bogieSemiSpacing_m) {
      n.fail("semi_wheelbase_m", "value " + std::to_string(p.semiWheelbase_m) +
                                     " must be smaller than bogie_semi_spacing_m");
    }
  }
  {
    const ConfigNode n = root.child("primary");
    p.primarySpring.stiffness_N_m = vec3(n, "spring_stiffness_n_m", stiff);
    p.primaryVerticalDamper = damper(n, "vertical_damper");
    p.rotaryArmJoint_N_m = vec3(n, "rotary_arm_joint_n_m", stiff);
    n.finish();
  }
  {
    const ConfigNode n = root.child("secondary");
    p.airSpring.stiffness_N_m = vec3(n, "air_spring_stiffness_n_m", stiff);
    p.secondaryVerticalDamper = damper(n, "vertical_damper");
    p.secondaryLateralDamper = damper(n, "lateral_damper");
    p.antiYawDamper = damper(n, "anti_yaw_damper");
    p.antiYawDampers = n.getBool("anti_yaw_dampers");
    const ConfigNode b = n.child("bump_stop");
    p.bumpStopClearance_m = b.getDouble("clearance_m", Bounds::between(0.0, 0.2));
    p.bumpStopStiffness_N_m = b.getDouble("stiffness_n_m", stiff);
    p.bumpStopCubic_N_m3 = b.getDouble("cubic_n_m3", Bounds::between(0.0, 1e15));
    b.finish();
    p.antiRollStiffness_Nm_rad = n.getDouble("anti_roll_stiffness_nm_rad", stiff);
    n.finish();
  }
  {
    const ConfigNode n = root.child("inter_car");
    p.couplerHeight_m = n.getDouble("coupler_height_m", len);
    p.couplerStiffness_N_m = vec3(n, "coupler_stiffness_n_m", stiff);
    p.couplerDamping_Ns_m = vec3(n, "coupler_damping_ns_m", damp);
    p.windshieldHalfSpan_m = n.getDouble("windshield_half_span_m", Bounds::between(0.0, 2.0));
    p.windshieldHeight_m = n.getDouble("windshield_height_m", len);
    p.windshieldDamper = damper(n, "windshield_damper");
    n.finish();
  }
  root.finish();
  return p;
}

}  // namespace railcosim::dynamics::config
