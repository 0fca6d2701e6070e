// Linearised modes of one car (issue 4): car-body bounce, pitch, lower and upper sway against an
// independent estimate from the suspension stiffnesses computed here; lateral stability with and
// without the anti-yaw dampers.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "dynamics_node/core/vehicle/ModalAnalysis.hpp"
#include "dynamics_node/core/vehicle/TrainDynamicsModel.hpp"
#include "dynamics_node/tests/VehicleTestSupport.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

std::vector<Mode> modesOf(const TrainSpec& spec, const DynamicsSettings& settings) {
  TrainDynamicsModel m(spec, test::sharedWheelRail(), nullptr, settings);
  return ModalAnalysis::compute(m.system(), m.layout(), m.equilibriumJacobian());
}

const Mode* find(const std::vector<Mode>& modes, const std::string& description) {
  for (const Mode& m : modes) {
    if (m.description == description) return &m;
  }
  return nullptr;
}

double series(double a, double b) {
  return 1.0 / (1.0 / a + 1.0 / b);
}

// Independent estimates: bounce and pitch from the car body on the secondary in series with the
// primary springs per bogie (bogie masses neglected); sway from a 4-DOF lateral–roll model
// assembled here from the spring stiffnesses, heights and spans (below).
TEST(ModalAnalysis, CarBodyModesMatchTheSuspensionEstimate) {
  config::DynamicsCase dc = test::paperCase();
  dc.train.cars.resize(1);
  const auto modes = modesOf(dc.train, dc.settings);
  const VehicleParams& v = dc.train.vehicle;
  const double pi = std::acos(-1.0), g = dc.train.gravity_m_s2;
  const double m = v.carBody.mass_kg;
  const double kzBogie =
      series(2 * v.airSpring.stiffness_N_m.z(), 4 * v.primarySpring.stiffness_N_m.z());
  const double bounce = std::sqrt(2 * kzBogie / m) / (2 * pi);
  const double pitch =
      std::sqrt(2 * kzBogie * v.bogieSemiSpacing_m * v.bogieSemiSpacing_m / v.carBody.iyy_kgm2) /
      (2 * pi);
  // Sway: lateral–roll model of the car body (y, φ) on both bogies moving together (y_b, φ_b),
  // the wheelsets fixed; each spring adds k·a·aᵀ for its deflection a·q; preloads give the
  // gravity terms F·d (upward force F at height d above the CG of the body it acts on).
  Eigen::Matrix4d K = Eigen::Matrix4d::Zero();
  auto spring = [&K](double k, const Eigen::Vector4d& a, double count) {
    K += count * k * a * a.transpose();
  };
  const double hc = v.carBody.cgHeight_m, hb = v.bogie.cgHeight_m, zs = v.secondaryHeight_m;
  const double b2 = v.secondaryHalfSpan_m, b1 = v.primaryHalfSpan_m;
  spring(v.airSpring.stiffness_N_m.y(), Eigen::Vector4d(1, -(zs - hc), -1, zs - hb), 4);
  spring(v.airSpring.stiffness_N_m.z(), Eigen::Vector4d(0, b2, 0, -b2), 4);
  spring(v.antiRollStiffness_Nm_rad, Eigen::Vector4d(0, 1, 0, -1), 2);
  const double zp = v.primaryHeight_m, zj = dc.train.wheelRail.r0_mm * 1e-3;
  spring(v.primarySpring.stiffness_N_m.y(), Eigen::Vector4d(0, 0, 1, -(zp - hb)), 8);
  spring(v.rotaryArmJoint_N_m.y(), Eigen::Vector4d(0, 0, 1, -(zj - hb)), 8);
  spring(v.primarySpring.stiffness_N_m.z(), Eigen::Vector4d(0, 0, 0, b1), 8);
  K(1, 1) += m * g * (zs - hc);                          // air springs on the body
  K(3, 3) += -m * g * (zs - hb);                         // body weight on the bogies
  K(3, 3) += (m + 2 * v.bogie.mass_kg) * g * (zp - hb);  // primary springs on the bogies
  const Eigen::Vector4d mass(m, v.carBody.ixx_kgm2, 2 * v.bogie.mass_kg, 2 * v.bogie.ixx_kgm2);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix4d> es(K,
                                                               Eigen::Matrix4d(mass.asDiagonal()));
  const double lowerSway = std::sqrt(es.eigenvalues()[0]) / (2 * pi);
  const double upperSway = std::sqrt(es.eigenvalues()[1]) / (2 * pi);

  struct Case {
    const char* description;
    double estimate;
  } cases[] = {{"car 0 body bounce", bounce},
               {"car 0 body pitch", pitch},
               {"car 0 body lower sway", lowerSway},
               {"car 0 body upper sway", upperSway}};
  for (const Case& c : cases) {
    const Mode* mode = find(modes, c.description);
    ASSERT_NE(mode, nullptr) << c.description;
    std::printf("%-24s model %.3f Hz (zeta %.3f), estimate %.3f Hz\n", c.description,
                mode->frequency_Hz, mode->dampingRatio, c.estimate);
    EXPECT_NEAR(mode->frequency_Hz, c.estimate, 0.05 * c.estimate) << c.description;
  }
  // Published range for such cars (references.md): lower sway 0.5–0.8 Hz. Bounce (0.9–1.2 Hz)
  // and pitch (1.1–1.4 Hz) come out lower with the Table 1 air springs (docs/vehicle.md §6).
  EXPECT_GT(find(modes, "car 0 body lower sway")->frequency_Hz, 0.5);
  EXPECT_LT(find(modes, "car 0 body lower sway")->frequency_Hz, 0.8);
}

/// Least damping ratio of the modes dominated by a bogie or a wheelset (bogie hunting).
double bogieHuntingDamping(const TrainSpec& spec, const DynamicsSettings& settings) {
  double zeta = 1e9;
  for (const Mode& m : modesOf(spec, settings)) {
    const bool running = m.description.find("bogie") != std::string::npos ||
                         m.description.find("wheelset") != std::string::npos;
    if (running) zeta = std::min(zeta, m.dampingRatio);
  }
  return zeta;
}

// Bogie hunting: with the Table 1 anti-yaw dampers no bogie/wheelset mode is unstable at
// 360 km/h; without them bogie hunting sets in below 360 km/h (speed found by bisection on the
// linearised model, printed).
TEST(ModalAnalysis, AntiYawDampersStabiliseBogieHuntingAt360) {
  config::DynamicsCase dc = test::paperCase();
  dc.train.cars.resize(1);
  TrainSpec with = dc.train;
  with.speed_mps = 100.0;
  const double zetaWith = bogieHuntingDamping(with, dc.settings);
  TrainSpec without = with;
  without.vehicle.antiYawDampers = false;
  const double zetaWithout = bogieHuntingDamping(without, dc.settings);
  std::printf(
      "360 km/h: least bogie/wheelset damping ratio with anti-yaw dampers %.4f, without "
      "%.4f\n",
      zetaWith, zetaWithout);
  EXPECT_GT(zetaWith, 0.0);
  EXPECT_LT(zetaWithout, 0.0);
  double lo = 40.0, hi = 100.0;  // [m/s]: stable at lo, unstable at hi
  without.speed_mps = lo;
  ASSERT_GT(bogieHuntingDamping(without, dc.settings), 0.0);
  for (int k = 0; k < 7; ++k) {
    without.speed_mps = 0.5 * (lo + hi);
    (bogieHuntingDamping(without, dc.settings) > 0.0 ? lo : hi) = without.speed_mps;
  }
  std::printf("without anti-yaw dampers bogie hunting sets in at %.0f km/h\n", 1.8 * (lo + hi));
  EXPECT_LT(hi * 3.6, 360.0);
}

}  // namespace
}  // namespace railcosim::dynamics::vehicle

namespace railcosim::dynamics::vehicle {
namespace {

/// The least damped mode below 5 Hz.
Mode leastDampedBelow5Hz(const std::vector<Mode>& modes) {
  Mode worst;
  worst.dampingRatio = 1e9;
  for (const Mode& m : modes) {
    if (m.frequency_Hz < 5.0 && m.dampingRatio < worst.dampingRatio) worst = m;
  }
  return worst;
}

// Car-body hunting (issue 12 item 4, docs/vehicle.md §6.1). The Table 1 pair (S1002 at 1353 mm
// on 60E1 1:40) has λe ≈ 0.015, a bogie kinematic wavelength λt ≈ 59 m (Klingel, references.md)
// and so a kinematic frequency of 1.7 Hz at 360 km/h, close to the car-body sway and yaw modes:
// the least damped low-frequency mode is a car-body mode in which the bogies and wheelsets carry
// a large energy share — the low-conicity carbody hunting / swaying reported for Chinese
// high-speed trains (Shock and Vibration 2020, art. 6671049; minimum conicity 0.03–0.05 to avoid
// it: Shock and Vibration 2021, art. 6509950). With the 1360 mm flange back (λe ≈ 0.18 at 3 mm)
// no car-body mode couples to the running gear and the least damped mode is bogie hunting.
TEST(ModalAnalysis, CarBodyHuntingIsALowConicityMode) {
  config::DynamicsCase dc = test::paperCase();
  dc.train.cars.resize(1);
  const Mode low = leastDampedBelow5Hz(modesOf(dc.train, dc.settings));
  std::printf("flange back 1353 mm: least damped %.3f Hz, zeta %.4f, running gear %.0f %%: %s\n",
              low.frequency_Hz, low.dampingRatio, 100.0 * low.runningGearShare,
              low.description.c_str());
  EXPECT_NE(low.description.find("body hunting"), std::string::npos) << low.description;
  EXPECT_GT(low.runningGearShare, 0.25);
  // Between the car-body upper sway (≈ 0.95 Hz, CarBodyModesMatchTheSuspensionEstimate) and the
  // free bogie's kinematic frequency V/λt (1.7 Hz): the coupled mode lies in between.
  EXPECT_GT(low.frequency_Hz, 0.95);
  EXPECT_LT(low.frequency_Hz, 1.7);

  TrainSpec wide = dc.train;
  wide.wheelRail.flangeBack_mm = 1360.0;
  TrainDynamicsModel m(wide, std::make_shared<const WheelRailSetup>(wide.wheelRail), nullptr,
                       dc.settings);
  const auto modes = ModalAnalysis::compute(m.system(), m.layout(), m.equilibriumJacobian());
  for (const Mode& mode : modes) {
    EXPECT_EQ(mode.description.find("body hunting"), std::string::npos) << mode.description;
  }
  const Mode low1360 = leastDampedBelow5Hz(modes);
  std::printf("flange back 1360 mm: least damped %.3f Hz, zeta %.4f: %s\n", low1360.frequency_Hz,
              low1360.dampingRatio, low1360.description.c_str());
  EXPECT_NE(low1360.description.find("bogie"), std::string::npos) << low1360.description;
}

}  // namespace
}  // namespace railcosim::dynamics::vehicle
