// The train on the flexible slab track (docs/track.md §8, issue 12 item 1): the track sections
// are states of the model, the wheel–rail contact sees the rail displacement, and the wheelset
// modes on the track are those of a wheelset on a resilient track (P2), not on a rigid rail.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "dynamics_node/core/track/MovingTrackSection.hpp"
#include "dynamics_node/core/vehicle/ModalAnalysis.hpp"
#include "dynamics_node/core/vehicle/TrainDynamicsModel.hpp"
#include "dynamics_node/tests/VehicleTestSupport.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

config::DynamicsCase oneCar(TrackModel model) {
  config::DynamicsCase dc = test::paperCase();
  dc.train.cars.resize(1);
  dc.train.track.model = model;
  return dc;
}

// Static: every rail section is pressed down by its wheel load P over the section's static
// stiffness 1/α(0) (= the continuous track's, by construction of the fit), the slab by P over
// its support, and the wheelset sits lower than on the rigid track by exactly the rail
// deflection (same loads, same Hertz approach): the contact uses the rail displacement.
TEST(SlabTrack, StaticRailDeflectionIsTheWheelLoadOverTheTrackStiffness) {
  const config::DynamicsCase slab = oneCar(TrackModel::Slab), rigid = oneCar(TrackModel::Rigid);
  TrainDynamicsModel ms(slab.train, test::sharedWheelRail(), nullptr, slab.settings);
  TrainDynamicsModel mr(rigid.train, test::sharedWheelRail(), nullptr, rigid.settings);
  // 4 wheelsets × 2 sides × (rail y, rail z, slab z) coordinates, positions and velocities.
  EXPECT_EQ(ms.system().stateSize() - mr.system().stateSize(), 2 * 4 * 2 * 3);
  const auto section = track::MovingTrackSection::fit(slab.train.track.slab);
  const double alpha0 = section.verticalReceptance(0.0).real();
  const auto rec = ms.wheelForces();
  const auto recRigid = mr.wheelForces();
  const Eigen::VectorXd& y = ms.state();
  const Eigen::VectorXd& yr = mr.state();
  const auto& car = ms.layout().cars[0];
  for (std::size_t w = 0; w < 4; ++w) {
    const auto& ws = ms.system().wheelsets()[static_cast<std::size_t>(car.wheelsets[w])];
    const int zWs = ms.system().frames()[static_cast<std::size_t>(ws.frame)].dof[2];
    const int zWsRigid =
        mr.system()
            .frames()[static_cast<std::size_t>(
                mr.system()
                    .wheelsets()[static_cast<std::size_t>(mr.layout().cars[0].wheelsets[w])]
                    .frame)]
            .dof[2];
    for (std::size_t side = 0; side < 2; ++side) {
      const double P = rec[2 * static_cast<std::size_t>(car.wheelsets[w]) + side].force.force_N.z();
      const double Prigid =
          recRigid[2 * static_cast<std::size_t>(car.wheelsets[w]) + side].force.force_N.z();
      EXPECT_NEAR(P, Prigid, 1e-6 * Prigid);
      const int zRail = ms.system().frames()[static_cast<std::size_t>(car.rails[w][side])].dof[2];
      const int zSlab = ms.system().frames()[static_cast<std::size_t>(car.slabs[w][side])].dof[2];
      EXPECT_NEAR(y[zRail], -P * alpha0, 1e-6 * P * alpha0) << "wheelset " << w;
      EXPECT_NEAR(y[zSlab], -P / section.supportStiffness_N_m, 1e-6 * P * alpha0);
      // Both sides deflect alike (symmetric car): the wheelset drops by the rail deflection.
      EXPECT_NEAR(y[zWs] - yr[zWsRigid], y[zRail], 1e-3 * std::fabs(y[zRail]));
    }
  }
}

// Modal analysis sees the track states: the wheelset vertical and roll modes, at 169–182 Hz with
// ζ = 0.004–0.022 on the rigid track (docs/contact.md §8), become the wheelset-on-track (P2)
// modes, which lie at 40–100 Hz and are strongly damped by the rail pads on real track (Knothe
// & Grassie 1993, VSD 22, §3: P2 resonance 50–100 Hz, damping ratio of order 0.1–0.5). Criterion:
// every mode led by a wheelset's vertical or roll motion lies in 30–120 Hz with ζ ≥ 0.1.
TEST(SlabTrack, WheelsetModesOnTheTrackAreTheDampedP2Modes) {
  const config::DynamicsCase dc = oneCar(TrackModel::Slab);
  TrainDynamicsModel m(dc.train, test::sharedWheelRail(), nullptr, dc.settings);
  const auto modes = ModalAnalysis::compute(m.system(), m.layout(), m.equilibriumJacobian());
  int wheelsetModes = 0, trackModes = 0;
  for (const Mode& mode : modes) {
    const std::string& d = mode.description;
    if (d.find(" rail ") != std::string::npos || d.find(" slab ") != std::string::npos)
      ++trackModes;
    if (d.find("wheelset") == std::string::npos) continue;
    if (d.find("vertical") == std::string::npos && d.find("roll") == std::string::npos) continue;
    if (d.find(" rail ") != std::string::npos || d.find(" slab ") != std::string::npos) continue;
    ++wheelsetModes;
    EXPECT_GT(mode.frequency_Hz, 30.0) << d;
    EXPECT_LT(mode.frequency_Hz, 120.0) << d;
    EXPECT_GE(mode.dampingRatio, 0.1) << d << " at " << mode.frequency_Hz << " Hz";
  }
  EXPECT_EQ(wheelsetModes, 8);  // vertical and roll of 4 wheelsets
  EXPECT_GT(trackModes, 0);
}

}  // namespace
}  // namespace railcosim::dynamics::vehicle
