// The dynamics case reader: the paper case reads; malformed values give one-line errors naming
// the file, the YAML path, the value and what is allowed.
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "common/config/CaseDocument.hpp"
#include "common/config/CaseOverrides.hpp"
#include "common/config/ConfigError.hpp"
#include "dynamics_node/app/MakeDynamicsModel.hpp"
#include "dynamics_node/config/DynamicsCaseReader.hpp"
#include "dynamics_node/config/VehicleFileReader.hpp"

namespace railcosim::dynamics::config {
namespace {

const std::string kVehicle = std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/vehicle_crh3.yaml";

std::string caseText(const std::string& dynamicsExtra) {
  return "run: {t_end_s: 1.0, dt_s: 0.001}\n"
         "train:\n  speed_m_s: 100.0\n  area_m2: 11.2\n  cars:\n"
         "    - {name: head, length_m: 25.675}\n    - {name: tail, length_m: 25.675}\n"
         "dynamics:\n  vehicle_file: " +
         kVehicle + "\n" + dynamicsExtra;
}

std::string errorOf(const std::string& text) {
  try {
    config::readDynamicsCase(railcosim::config::CaseDocument::fromText(text, "case.yaml"));
  } catch (const railcosim::config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DynamicsCaseReader, ReadsThePaperCase) {
  const auto dc = config::readDynamicsCase(railcosim::config::CaseDocument::fromFile(
      std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/dynamics_standalone.yaml"));
  EXPECT_EQ(dc.train.cars.size(), 3u);
  EXPECT_DOUBLE_EQ(dc.train.speed_mps, 100.0);
  EXPECT_DOUBLE_EQ(dc.train.vehicle.carBody.mass_kg, 38884.0);
  EXPECT_DOUBLE_EQ(dc.train.vehicle.antiYawDamper.damping_Ns_m, 225000.0);
  EXPECT_DOUBLE_EQ(dc.train.wheelRail.flangeBack_mm, 1353.0);
  EXPECT_DOUBLE_EQ(dc.train.headTrackX0_m, -100.0 - 0.5 * 25.675);  // nose_start_x_m
  EXPECT_EQ(dc.settings.integrator.substeps, 2);
  EXPECT_DOUBLE_EQ(dc.train.track.slab.padVerticalStiffness_N_m, 6.0e7);
  EXPECT_DOUBLE_EQ(dc.train.track.slab.fastenerSpacing_m, 0.65);
}

TEST(DynamicsCaseReader, MinimalCaseUsesDefaults) {
  const auto dc = config::readDynamicsCase(
      railcosim::config::CaseDocument::fromText(caseText(""), "case.yaml"));
  EXPECT_EQ(dc.train.cars.size(), 2u);
  EXPECT_EQ(dc.irregularity.source, config::IrregularitySpec::Source::Spectrum);
  EXPECT_EQ(dc.train.track.model, vehicle::TrackModel::Rigid);  // no dynamics.track: rigid
}

TEST(DynamicsCaseReader, RejectsMalformedValuesWithPathAndAllowed) {
  struct Bad {
    std::string extra, path, hint;
  } cases[] = {
      {"  integrator: {substeps: 0}\n", "dynamics.integrator.substeps", "0"},
      {"  integratr: {substeps: 2}\n", "integratr", "allowed"},
      {"  loads_interpolation: cubic\n", "dynamics.loads_interpolation", "hold"},
      {"  irregularity: {spectrum: flat}\n", "dynamics.irregularity.spectrum", "german-low"},
      {"  irregularity: {dx_m: 0.8}\n", "dynamics.irregularity.lambda_min_m", "Nyquist"},
      {"  wheel_rail: {friction: -0.1}\n", "dynamics.wheel_rail.friction", "-0.1"},
      {"  wheel_rail: {flange_back_mm: 1500}\n", "dynamics.wheel_rail.flange_back_mm", "gauge"},
      {"  irregularity: {source: csv}\n", "dynamics.irregularity.file", ""},
      {"  track: {model: ballast}\n", "dynamics.track.model", "slab"},
      {"  track: {model: slab, slab: {pad_vertical_stiffness_n_m: 1.0e3}}\n",
       "dynamics.track.slab.pad_vertical_stiffness_n_m", "5e+06"},
      {"  track: {model: slab, slab: {rail_mass_kg: 60}}\n", "rail_mass_kg", "rail_mass_kg_m"},
  };
  for (const Bad& b : cases) {
    const std::string e = errorOf(caseText(b.extra));
    EXPECT_NE(e.find("case.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find(b.path), std::string::npos) << b.path << ": " << e;
    EXPECT_NE(e.find(b.hint), std::string::npos) << b.hint << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(DynamicsCaseReader, VehicleFileErrorsNameTheFile) {
  const std::string e = errorOf(
      "run: {t_end_s: 1.0, dt_s: 0.001}\ntrain: {speed_m_s: 100.0, cars: [{name: a, length_m: "
      "25.0}]}\ndynamics: {vehicle_file: /nonexistent/vehicle.yaml}\n");
  EXPECT_NE(e.find("/nonexistent/vehicle.yaml"), std::string::npos) << e;
}

// base.yaml carries the vehicle inline (self-contained case text for DDS); it must be the same
// data as cases/paper/vehicle_crh3.yaml.
TEST(DynamicsCaseReader, InlineVehicleOfThePaperCaseEqualsTheVehicleFile) {
  const auto dc = config::readDynamicsCase(railcosim::config::CaseDocument::fromFile(
      std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/base.yaml"));
  const auto file = config::VehicleFileReader::read(kVehicle);
  const auto& a = dc.train.vehicle;
  EXPECT_EQ(std::memcmp(&a.carBody, &file.carBody, sizeof a.carBody), 0);
  EXPECT_EQ(std::memcmp(&a.bogie, &file.bogie, sizeof a.bogie), 0);
  EXPECT_EQ(std::memcmp(&a.wheelset, &file.wheelset, sizeof a.wheelset), 0);
  const double* pa = &a.axleBoxMass_kg;
  const double* pf = &file.axleBoxMass_kg;
  for (int k = 0; k < 2; ++k) EXPECT_EQ(pa[k], pf[k]);
  EXPECT_EQ(a.lateralDampersPerBogie, file.lateralDampersPerBogie);
  EXPECT_EQ(a.bogieSemiSpacing_m, file.bogieSemiSpacing_m);
  EXPECT_EQ(a.primaryHeight_m, file.primaryHeight_m);
  EXPECT_EQ(a.armLength_m, file.armLength_m);
  EXPECT_EQ(a.secondaryHeight_m, file.secondaryHeight_m);
  EXPECT_EQ(a.floorHeight_m, file.floorHeight_m);
  EXPECT_EQ(a.primarySpring.stiffness_N_m, file.primarySpring.stiffness_N_m);
  EXPECT_EQ(a.rotaryArmJoint_N_m, file.rotaryArmJoint_N_m);
  EXPECT_EQ(a.airSpring.stiffness_N_m, file.airSpring.stiffness_N_m);
  EXPECT_EQ(a.antiYawDamper.damping_Ns_m, file.antiYawDamper.damping_Ns_m);
  EXPECT_EQ(a.antiYawDamper.seriesStiffness_N_m, file.antiYawDamper.seriesStiffness_N_m);
  EXPECT_EQ(a.secondaryLateralDamper.damping_Ns_m, file.secondaryLateralDamper.damping_Ns_m);
  EXPECT_EQ(a.primaryVerticalDamper.seriesStiffness_N_m,
            file.primaryVerticalDamper.seriesStiffness_N_m);
  EXPECT_EQ(a.bumpStopClearance_m, file.bumpStopClearance_m);
  EXPECT_EQ(a.bumpStopCubic_N_m3, file.bumpStopCubic_N_m3);
  EXPECT_EQ(a.antiRollStiffness_Nm_rad, file.antiRollStiffness_Nm_rad);
  EXPECT_EQ(a.couplerStiffness_N_m, file.couplerStiffness_N_m);
  EXPECT_EQ(a.windshieldDamper.damping_Ns_m, file.windshieldDamper.damping_Ns_m);
  EXPECT_EQ(a.windshieldHeight_m, file.windshieldHeight_m);
}

TEST(DynamicsCaseReader, VehicleInlineAndFileAreExclusive) {
  const std::string e = errorOf(caseText("  vehicle: {}\n"));
  EXPECT_NE(e.find("dynamics.vehicle"), std::string::npos) << e;
  EXPECT_NE(e.find("exactly one"), std::string::npos) << e;
}

// Issue 12 item 6: the generated track depends on spectrum, seed, band and x only. The paper case
// (7.562 s) and the same case run for 30 s (3 km, more than the 2 km period) must see the same
// rails over the stretch the shorter run covers (head CG start −112.8 m, 7.562 s at 100 m/s,
// the tail 76 m behind). Before the fix the default period followed run.t_end_s (2000 m vs
// 3500 m here), which changed every FFT line.
TEST(DynamicsCaseReader, IrregularityDoesNotDependOnTheRunLength) {
  const std::string path =
      std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/dynamics_standalone.yaml";
  const auto shortDoc = railcosim::config::CaseDocument::fromFile(path);
  const auto longDoc = railcosim::config::CaseDocument::fromText(
      railcosim::config::applyOverrides(shortDoc.text(), path, {"run.t_end_s=30"}), path);
  const auto shortCase = config::readDynamicsCase(shortDoc);
  const auto longCase = config::readDynamicsCase(longDoc);
  ASSERT_DOUBLE_EQ(longCase.t_end_s, 30.0);
  const auto a = app::makeIrregularity(shortCase.irregularity);
  const auto b = app::makeIrregularity(longCase.irregularity);
  ASSERT_TRUE(a && b);
  const double x0 = shortCase.train.headTrackX0_m - 100.0;
  const double x1 = shortCase.train.headTrackX0_m + shortCase.train.speed_mps * shortCase.t_end_s;
  double ss = 0.0;
  int n = 0, differ = 0;
  for (double x = x0; x <= x1; x += 0.1, ++n) {
    const auto ra = a->at(x), rb = b->at(x);
    differ += ra.zLeft_m != rb.zLeft_m || ra.zRight_m != rb.zRight_m || ra.yLeft_m != rb.yLeft_m ||
              ra.yRight_m != rb.yRight_m || ra.dzLeft != rb.dzLeft || ra.dyRight != rb.dyRight;
    ss += ra.zLeft_m * ra.zLeft_m + ra.yLeft_m * ra.yLeft_m;
  }
  EXPECT_EQ(differ, 0) << "of " << n << " positions";
  // Not trivially equal: TB/T 3352 2–200 m has an rms of a few mm per component.
  EXPECT_GT(std::sqrt(ss / n), 0.5e-3);
}

}  // namespace
}  // namespace railcosim::dynamics::config
