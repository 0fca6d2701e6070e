#include "dynamics_node/core/vehicle/TrainBuilder.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "dynamics_node/core/track/MovingTrackSection.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

using Eigen::Vector3d;

/// Coordinates of one rigid body with 5 DOF (y, z, roll, pitch, yaw; x prescribed).
AttachmentFrame fiveDof(MultibodySystem& sys, const Vector3d& origin, double mass, double ixx,
                        double iyy, double izz) {
  AttachmentFrame f;
  f.origin_m = origin;
  f.dof[1] = sys.addCoordinate(mass);
  f.dof[2] = sys.addCoordinate(mass);
  f.dof[3] = sys.addCoordinate(ixx);
  f.dof[4] = sys.addCoordinate(iyy);
  f.dof[5] = sys.addCoordinate(izz);
  return f;
}

/// Marker on frame at the absolute train-frame point p.
Marker at(const MultibodySystem& sys, int frame, const Vector3d& p) {
  return Marker{frame, p - sys.frames()[static_cast<std::size_t>(frame)].origin_m};
}

/// A series damper from a to b along axis with the parameters d.
MaxwellDamper seriesDamper(const Marker& a, const Marker& b, const Vector3d& axis,
                           const SeriesDamper& d) {
  MaxwellDamper m;
  m.a = a;
  m.b = b;
  m.axis = axis;
  m.damping_Ns_m = d.damping_Ns_m;
  m.seriesStiffness_N_m = d.seriesStiffness_N_m;
  return m;
}

}  // namespace

TrainBuilder::TrainBuilder(const TrainSpec& spec, const contact::WheelRailContact& contact)
    : spec_(spec),
      p_(spec.vehicle),
      g_(spec.gravity_m_s2),
      r0_(spec.wheelRail.r0_mm * 1e-3),
      wsMass_(p_.wheelset.mass_kg + 2.0 * p_.axleBoxMass_kg),
      // Static loads carried by the nominal configuration (symmetric car).
      airSpringLoad_(0.25 * p_.carBody.mass_kg * g_),
      primaryLoad_(0.125 * (p_.carBody.mass_kg + 2.0 * p_.bogie.mass_kg) * g_) {
  const double contactHalfSpan = (0.5 * spec.wheelRail.flangeBack_mm + 70.0) * 1e-3;
  sys_ = std::make_unique<MultibodySystem>(contact, spec.speed_mps, r0_, contactHalfSpan);
}

/// Flexible track: one section fitted to the track receptance, copied under every wheel; the
/// ground frame (no coordinates) carries the slab supports.
void TrainBuilder::addTrackGround() {
  if (spec_.track.model != TrackModel::Slab) return;
  section_ = track::MovingTrackSection::fit(spec_.track.slab, spec_.track.fitBand_Hz);
  ground_ = sys_->addFrame(AttachmentFrame{});
}

/// Car body with its two bogies and their suspensions, CG at x = xCar.
TrainLayout::Car TrainBuilder::addCar(double xCar) {
  TrainLayout::Car car;
  car.x_m = xCar;
  car.bogieSemiSpacing_m = p_.bogieSemiSpacing_m;
  car.floorHeight_m = p_.floorHeight_m;
  car.cgHeight_m = p_.carBody.cgHeight_m;
  car.floorInset_m = p_.floorInset_m;
  const double mCb = p_.carBody.mass_kg;
  const int body =
      sys_->addFrame(fiveDof(*sys_, Vector3d(xCar, 0.0, p_.carBody.cgHeight_m), mCb,
                             p_.carBody.ixx_kgm2, p_.carBody.iyy_kgm2, p_.carBody.izz_kgm2));
  sys_->addConstantForce(sys_->frames()[static_cast<std::size_t>(body)].dof[2], -mCb * g_);
  sys_->addLoadInput(body);
  car.body = body;
  for (int bi = 0; bi < 2; ++bi) {
    const double xB = xCar + (bi == 0 ? 1.0 : -1.0) * p_.bogieSemiSpacing_m;
    addBogie(car, bi, xB);
  }
  return car;
}

/// Coupler and windshield dampers between the car ahead and `body`, at the gap x = xEnd.
void TrainBuilder::addCoupling(int aheadBody, int body, double xEnd) {
  const Vector3d pc(xEnd, 0.0, p_.couplerHeight_m);
  sys_->addBushing(Bushing{at(*sys_, aheadBody, pc), at(*sys_, body, pc), p_.couplerStiffness_N_m,
                           p_.couplerDamping_Ns_m, Vector3d::Zero()});
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const Vector3d pw(xEnd, s * p_.windshieldHalfSpan_m, p_.windshieldHeight_m);
    sys_->addMaxwellDamper(seriesDamper(at(*sys_, aheadBody, pw), at(*sys_, body, pw),
                                        Vector3d::UnitX(), p_.windshieldDamper));
  }
}

/// Bogie frame bi of the car at x = xB with its wheelsets and secondary suspension.
void TrainBuilder::addBogie(TrainLayout::Car& car, int bi, double xB) {
  const double mB = p_.bogie.mass_kg;
  const int bogie =
      sys_->addFrame(fiveDof(*sys_, Vector3d(xB, 0.0, p_.bogie.cgHeight_m), mB, p_.bogie.ixx_kgm2,
                             p_.bogie.iyy_kgm2, p_.bogie.izz_kgm2));
  sys_->addConstantForce(sys_->frames()[static_cast<std::size_t>(bogie)].dof[2], -mB * g_);
  car.bogies[static_cast<std::size_t>(bi)] = bogie;
  for (int wi = 0; wi < 2; ++wi) {
    const double xW = xB + (wi == 0 ? 1.0 : -1.0) * p_.semiWheelbase_m;
    addWheelset(car, static_cast<std::size_t>(2 * bi + wi), bogie, xB, xW);
  }
  addSecondary(car.body, bogie, xB);
}

/// Wheelset `index` of the car at x = xW, the track under it and its two axle boxes.
void TrainBuilder::addWheelset(TrainLayout::Car& car, std::size_t index, int bogie, double xB,
                               double xW) {
  const double mAb = p_.axleBoxMass_kg, b1 = p_.primaryHalfSpan_m;
  AttachmentFrame wf =
      fiveDof(*sys_, Vector3d(xW, 0.0, r0_), wsMass_, p_.wheelset.ixx_kgm2 + 2.0 * mAb * b1 * b1,
              p_.wheelset.iyy_kgm2, p_.wheelset.izz_kgm2 + 2.0 * mAb * b1 * b1);
  const int ws = sys_->addFrame(wf);
  sys_->addConstantForce(wf.dof[2], -wsMass_ * g_);
  sys_->markCyclic(wf.dof[4]);
  car.wheelsets[index] = static_cast<int>(sys_->wheelsets().size());
  ContactWheelset contactWs{ws, xW, p_.wheelset.iyy_kgm2};
  if (section_) addTrackSection(car, index, xW, contactWs);
  sys_->addWheelset(contactWs);
  const double inward = xB > xW ? 1.0 : -1.0;  // towards the bogie centre
  for (int side = 0; side < 2; ++side) addAxleBox(wf, bogie, xW, inward, side == 0 ? 1.0 : -1.0);
}

/// A moving slab-track section under each wheel (docs/track.md §8): rail (y, z) on the pads to
/// the slab (z; laterally fixed), slab on its support to the ground.
void TrainBuilder::addTrackSection(TrainLayout::Car& car, std::size_t index, double xW,
                                   ContactWheelset& contactWs) {
  const track::MovingTrackSection& sec = *section_;
  for (std::size_t side = 0; side < 2; ++side) {
    const double yRail = (side == 0 ? 1.0 : -1.0) * 0.5 * spec_.wheelRail.gauge_mm * 1e-3;
    AttachmentFrame rf, sf;
    rf.origin_m = sf.origin_m = Vector3d(xW, yRail, 0.0);
    rf.dof[1] = sys_->addCoordinate(sec.railLateralMass_kg);
    rf.dof[2] = sys_->addCoordinate(sec.railMass_kg);
    sf.dof[2] = sys_->addCoordinate(sec.slabMass_kg);
    const int rail = sys_->addFrame(rf), slab = sys_->addFrame(sf);
    sys_->addBushing(Bushing{Marker{slab, Vector3d::Zero()}, Marker{rail, Vector3d::Zero()},
                             Vector3d(0.0, sec.padLateralStiffness_N_m, sec.padStiffness_N_m),
                             Vector3d(0.0, sec.padLateralDamping_Ns_m, sec.padDamping_Ns_m),
                             Vector3d::Zero()});
    sys_->addBushing(Bushing{Marker{ground_, Vector3d::Zero()}, Marker{slab, Vector3d::Zero()},
                             Vector3d(0.0, 0.0, sec.supportStiffness_N_m),
                             Vector3d(0.0, 0.0, sec.supportDamping_Ns_m), Vector3d::Zero()});
    contactWs.railFrame[side] = rail;
    car.rails[index][side] = rail;
    car.slabs[index][side] = slab;
  }
}

/// Axle box on side s (+1 left) of the wheelset frame wf and its primary suspension.
void TrainBuilder::addAxleBox(const AttachmentFrame& wf, int bogie, double xW, double inward,
                              double s) {
  const double b1 = p_.primaryHalfSpan_m;
  AttachmentFrame af = wf;  // translations, roll, yaw of the wheelset
  af.dof[4] = sys_->addCoordinate(p_.axleBoxPitchInertia_kgm2);
  const int box = sys_->addFrame(af);
  // Coil spring above the axle box.
  const Vector3d ps(xW, s * b1, p_.primaryHeight_m);
  Bushing spring{at(*sys_, box, ps), at(*sys_, bogie, ps), p_.primarySpring.stiffness_N_m,
                 p_.primarySpring.damping_Ns_m, Vector3d(0.0, 0.0, primaryLoad_)};
  sys_->addBushing(spring);
  // Rotary-arm joint at the arm end, axle height.
  const Vector3d pj(xW + inward * p_.armLength_m, s * b1, r0_);
  sys_->addBushing(Bushing{at(*sys_, box, pj), at(*sys_, bogie, pj), p_.rotaryArmJoint_N_m,
                           Vector3d::Zero(), Vector3d::Zero()});
  // Primary vertical damper with its joint stiffness.
  const Vector3d pd(xW - inward * p_.primaryDamperOffset_m, s * b1, p_.primaryHeight_m);
  sys_->addMaxwellDamper(seriesDamper(at(*sys_, box, pd), at(*sys_, bogie, pd), Vector3d::UnitZ(),
                                      p_.primaryVerticalDamper));
}

/// Secondary suspension between the bogie at x = xB and the car body.
void TrainBuilder::addSecondary(int body, int bogie, double xB) {
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const Vector3d pa(xB, s * p_.secondaryHalfSpan_m, p_.secondaryHeight_m);
    sys_->addBushing(Bushing{at(*sys_, bogie, pa), at(*sys_, body, pa), p_.airSpring.stiffness_N_m,
                             p_.airSpring.damping_Ns_m, Vector3d(0.0, 0.0, airSpringLoad_)});
    const Vector3d pv(xB, s * p_.secondaryDamperHalfSpan_m, p_.secondaryHeight_m);
    sys_->addMaxwellDamper(seriesDamper(at(*sys_, bogie, pv), at(*sys_, body, pv),
                                        Vector3d::UnitZ(), p_.secondaryVerticalDamper));
    if (p_.antiYawDampers) {
      const Vector3d py(xB, s * p_.antiYawHalfSpan_m, p_.antiYawHeight_m);
      sys_->addMaxwellDamper(seriesDamper(at(*sys_, bogie, py), at(*sys_, body, py),
                                          Vector3d::UnitX(), p_.antiYawDamper));
    }
  }
  for (int k = 0; k < p_.lateralDampersPerBogie; ++k) {
    const Vector3d pl(xB, 0.0, p_.lateralDamperHeight_m);
    sys_->addMaxwellDamper(seriesDamper(at(*sys_, bogie, pl), at(*sys_, body, pl),
                                        Vector3d::UnitY(), p_.secondaryLateralDamper));
  }
  const Vector3d pb(xB, 0.0, p_.bumpStopHeight_m);
  sys_->addBumpStop(BumpStop{at(*sys_, bogie, pb), at(*sys_, body, pb), Vector3d::UnitY(),
                             p_.bumpStopClearance_m, p_.bumpStopStiffness_N_m,
                             p_.bumpStopCubic_N_m3});
  sys_->addTorsionSpring(TorsionSpring{bogie, body, Component::Roll, p_.antiRollStiffness_Nm_rad});
}

std::unique_ptr<MultibodySystem> TrainBuilder::build(const TrainSpec& spec,
                                                     const contact::WheelRailContact& contact,
                                                     TrainLayout& layout) {
  if (spec.cars.empty()) throw std::invalid_argument("vehicle: the train needs at least one car");
  TrainBuilder train(spec, contact);
  layout.cars.clear();
  train.addTrackGround();
  double xCar = 0.0;
  for (std::size_t c = 0; c < spec.cars.size(); ++c) {
    if (c > 0) xCar -= 0.5 * (spec.cars[c - 1].length_m + spec.cars[c].length_m);
    const TrainLayout::Car car = train.addCar(xCar);
    if (c > 0) {
      train.addCoupling(layout.cars.back().body, car.body, xCar + 0.5 * spec.cars[c].length_m);
    }
    layout.cars.push_back(car);
  }
  return std::move(train.sys_);
}

}  // namespace railcosim::dynamics::vehicle
