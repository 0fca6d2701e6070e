// readCouplerSettings (CouplerConfigReader): a minimal case gives the defaults of the schema
// (common/config/CaseSchema.cpp, docs/case-format.md), every coupling key reaches its setting,
// and each bad key gives a ConfigError whose message names the YAML path of that key.
#include "coupler_node/config/CouplerConfigReader.hpp"

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/config/CaseDocument.hpp"
#include "common/config/ConfigError.hpp"

namespace railcosim::coupler::config {
namespace {

const std::string kRun = "run: {t_end_s: 1.0, dt_s: 0.01}\n";
const std::string kTrain = "train: {cars: [{name: head}, {name: tail}]}\n";

core::CouplerSettings read(const std::string& text) {
  return readCouplerSettings(railcosim::config::CaseDocument::fromText(text, "case.yaml"));
}

/// The message of the ConfigError the text gives ("" if it is accepted).
std::string errorOf(const std::string& text) {
  try {
    read(text);
  } catch (const railcosim::config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CouplerConfigReader, AMinimalCaseGivesTheDocumentedDefaults) {
  const core::CouplerSettings s = read(kRun + "coupling: {mode: implicit}\n" + kTrain);
  EXPECT_EQ(s.caseName, "case.yaml");
  EXPECT_EQ(s.t_end_s, 1.0);
  EXPECT_EQ(s.dt_s, 0.01);
  EXPECT_EQ(s.steps(), 100u);
  EXPECT_EQ(s.mode, core::CouplingMode::Implicit);
  EXPECT_EQ(s.scheme, core::SchemeKind::Serial);
  EXPECT_EQ(s.acceleration.kind, core::AccelerationKind::IqnIls);
  EXPECT_EQ(s.acceleration.relaxation, 0.5);
  EXPECT_EQ(s.acceleration.maxColumns, 50);
  EXPECT_EQ(s.acceleration.reuseSteps, 8);
  EXPECT_EQ(s.acceleration.filterEpsilon, 1e-10);
  EXPECT_EQ(s.convergence.kinematics.relative, 1e-6);
  EXPECT_EQ(s.convergence.kinematics.absolute, 0.0);
  EXPECT_EQ(s.convergence.loads.relative, 1e-6);
  EXPECT_EQ(s.convergence.loads.absolute, 0.0);
  EXPECT_EQ(s.convergence.minIterations, 1);
  EXPECT_EQ(s.convergence.maxIterations, 50);
  EXPECT_EQ(s.predictor, core::PredictorKind::Linear);
  EXPECT_EQ(s.divergence.growthFactor, 1e4);
  EXPECT_EQ(s.divergence.growthIterations, 5);
  EXPECT_EQ(s.checkpoint.everySteps, 0u);
  EXPECT_EQ(s.checkpoint.keep, 2);
  EXPECT_EQ(s.timeouts.startup_s, 60.0);
  EXPECT_EQ(s.timeouts.sample_s, 300.0);
  EXPECT_EQ(s.timeouts.peer_s, 2.5);
  EXPECT_EQ(s.progressInterval_s, 2.0);
  EXPECT_EQ(s.bodies, (std::vector<std::string>{"head", "tail"}));
  EXPECT_TRUE(s.fluidCommand.empty());
  EXPECT_TRUE(s.dynamicsCommand.empty());
  EXPECT_TRUE(s.needsFluid());
}

// accept_on_loads is a setting of implicit serial coupling: where it does not apply it is not
// used, and the coupler is given a note to log (so that --set coupling.mode=explicit on a case
// that sets it still runs).
TEST(CouplerConfigReader, AcceptOnLoadsIsUsedByImplicitSerialCouplingOnly) {
  const std::string c = "coupling: {accept_on_loads: true, ";
  const auto serial = read(kRun + c + "mode: implicit, scheme: serial}\n" + kTrain);
  EXPECT_TRUE(serial.convergence.acceptOnLoads);
  EXPECT_TRUE(serial.notes.empty());
  for (const std::string& other :
       {std::string("mode: implicit, scheme: parallel"), std::string("mode: explicit"),
        std::string("mode: one_way"), std::string("mode: none")}) {
    const auto s = read(kRun + c + other + "}\n" + kTrain);
    EXPECT_FALSE(s.convergence.acceptOnLoads) << other;
    ASSERT_EQ(s.notes.size(), 1u) << other;
    EXPECT_NE(s.notes[0].find("coupling.accept_on_loads: applies to implicit serial coupling "
                              "only; not used with mode "),
              std::string::npos)
        << s.notes[0];
  }
  EXPECT_TRUE(read(kRun + "coupling: {mode: explicit}\n" + kTrain).notes.empty());
}

TEST(CouplerConfigReader, EveryCouplingKeyReachesItsSetting) {
  const core::CouplerSettings s = read(
      "run: {t_end_s: 2.0, dt_s: 0.001, progress_interval_s: 5,\n"
      "      timeouts: {startup_s: 10, sample_s: 20, peer_s: 1.5}}\n"
      "coupling:\n"
      "  mode: explicit\n  scheme: parallel\n  acceleration: aitken\n  relaxation: 0.3\n"
      "  iqn_ils: {max_columns: 7, reuse_steps: 2, filter_epsilon: 1e-8}\n"
      "  tolerance: 1e-4\n  kinematics_tolerance: {absolute: 1e-9}\n"
      "  loads_tolerance: {relative: 1e-3, absolute: 10}\n"
      "  min_iterations: 2\n  max_iterations: 9\n  predictor: quadratic\n"
      "  divergence: {growth_factor: 100, growth_iterations: 3}\n"
      "  checkpoint: {interval_s: 0.05, keep: 4}\n"
      "launch: {fluid: fluid_node, dynamics: dynamics_node}\n" +
      kTrain);
  EXPECT_EQ(s.steps(), 2000u);
  EXPECT_EQ(s.progressInterval_s, 5.0);
  EXPECT_EQ(s.timeouts.startup_s, 10.0);
  EXPECT_EQ(s.timeouts.sample_s, 20.0);
  EXPECT_EQ(s.timeouts.peer_s, 1.5);
  EXPECT_EQ(s.mode, core::CouplingMode::Explicit);
  EXPECT_EQ(s.scheme, core::SchemeKind::Parallel);
  EXPECT_EQ(s.acceleration.kind, core::AccelerationKind::Aitken);
  EXPECT_EQ(s.acceleration.relaxation, 0.3);
  EXPECT_EQ(s.acceleration.maxColumns, 7);
  EXPECT_EQ(s.acceleration.reuseSteps, 2);
  EXPECT_EQ(s.acceleration.filterEpsilon, 1e-8);
  // The per-quantity relative tolerance falls back to coupling.tolerance.
  EXPECT_EQ(s.convergence.kinematics.relative, 1e-4);
  EXPECT_EQ(s.convergence.kinematics.absolute, 1e-9);
  EXPECT_EQ(s.convergence.loads.relative, 1e-3);
  EXPECT_EQ(s.convergence.loads.absolute, 10.0);
  EXPECT_EQ(s.convergence.minIterations, 2);
  EXPECT_EQ(s.convergence.maxIterations, 9);
  EXPECT_EQ(s.predictor, core::PredictorKind::Quadratic);
  EXPECT_EQ(s.divergence.growthFactor, 100.0);
  EXPECT_EQ(s.divergence.growthIterations, 3);
  EXPECT_EQ(s.checkpoint.everySteps, 50u);  // 0.05 s / 0.001 s
  EXPECT_EQ(s.checkpoint.keep, 4);
  EXPECT_EQ(s.fluidCommand, "fluid_node");
  EXPECT_EQ(s.dynamicsCommand, "dynamics_node");
}

TEST(CouplerConfigReader, EveryModeAndEnumerationIsMapped) {
  const std::vector<std::pair<std::string, core::CouplingMode>> modes = {
      {"none", core::CouplingMode::None},
      {"one_way", core::CouplingMode::OneWay},
      {"explicit", core::CouplingMode::Explicit},
      {"implicit", core::CouplingMode::Implicit}};
  for (const auto& [text, mode] : modes) {
    const core::CouplerSettings s = read(kRun + "coupling: {mode: " + text + "}\n" + kTrain);
    EXPECT_EQ(s.mode, mode) << text;
    EXPECT_EQ(core::toString(s.mode), text);
    EXPECT_EQ(s.needsFluid(), mode != core::CouplingMode::None) << text;
  }
  const core::CouplerSettings c = read(kRun +
                                       "coupling: {mode: implicit, acceleration: constant, "
                                       "predictor: constant}\n" +
                                       kTrain);
  EXPECT_EQ(c.acceleration.kind, core::AccelerationKind::Constant);
  EXPECT_EQ(c.predictor, core::PredictorKind::Constant);
}

TEST(CouplerConfigReader, ACaseWithoutCouplingIsRefusedNamingTheSection) {
  const std::string e = errorOf(kRun + kTrain);
  EXPECT_NE(e.find("coupling: missing required key 'coupling' (coupler_node needs it"),
            std::string::npos)
      << e;
}

TEST(CouplerConfigReader, EachBadKeyGivesAnErrorNamingTheKey) {
  // {coupling section or replaced line, the YAML path the message must name with its reason}
  struct Bad {
    std::string text;
    std::string expected;
  };
  const std::string c = "coupling: {mode: implicit, ";
  const std::vector<Bad> bad = {
      {kRun + "coupling: {mode: implicite}\n" + kTrain,
       "coupling.mode: 'implicite' is not allowed"},
      {kRun + c + "scheme: jacobi}\n" + kTrain, "coupling.scheme: 'jacobi' is not allowed"},
      {kRun + c + "acceleration: broyden}\n" + kTrain, "coupling.acceleration: 'broyden'"},
      {kRun + c + "predictor: cubic}\n" + kTrain, "coupling.predictor: 'cubic' is not allowed"},
      {kRun + c + "relaxation: 0}\n" + kTrain, "coupling.relaxation: value '0' is out of range"},
      {kRun + c + "max_iterations: 0}\n" + kTrain, "coupling.max_iterations: value '0' is out"},
      {kRun + c + "min_iterations: 4, max_iterations: 3}\n" + kTrain,
       "coupling.min_iterations: must not exceed coupling.max_iterations (3)"},
      {kRun + c + "accept_on_loads: maybe}\n" + kTrain, "coupling.accept_on_loads"},
      {kRun + c + "tolerance: -1}\n" + kTrain, "coupling.tolerance: value '-1' is out of range"},
      {kRun + c + "iqn_ils: {max_colums: 3}}\n" + kTrain,
       "coupling.iqn_ils.max_colums: unknown key 'max_colums'"},
      {kRun + c + "iqn_ils: {max_columns: 0}}\n" + kTrain,
       "coupling.iqn_ils.max_columns: value '0' is out of range"},
      {kRun + c + "kinematics_tolerance: {absolute: -1}}\n" + kTrain,
       "coupling.kinematics_tolerance.absolute: value '-1' is out of range"},
      {kRun + c + "divergence: {growth_iterations: 1}}\n" + kTrain,
       "coupling.divergence.growth_iterations: value '1' is out of range"},
      {kRun + c + "divergence: {growth_factor: 1}}\n" + kTrain,
       "coupling.divergence.growth_factor: value '1' is out of range"},
      {kRun + c + "checkpoint: {interval_steps: 5, interval_s: 0.05}}\n" + kTrain,
       "coupling.checkpoint.interval_s: set either coupling.checkpoint.interval_steps or "
       "interval_s, not both"},
      {kRun + c + "checkpoint: {interval_s: 0.015}}\n" + kTrain,
       "coupling.checkpoint.interval_s: 0.015000 s is not a whole multiple of run.dt_s"},
      {kRun + c + "checkpoint: {keep: 0}}\n" + kTrain,
       "coupling.checkpoint.keep: value '0' is out of range"},
      {kRun + c + "mod: implicit}\n" + kTrain, "coupling.mod: unknown key 'mod'"},
      {"run: {t_end_s: 1.0, dt_s: 0.03}\ncoupling: {mode: implicit}\n" + kTrain,
       "run.dt_s: run.t_end_s must be a whole multiple of run.dt_s"},
      {"run: {t_end_s: 1.0, dt_s: 0.01, timeouts: {peer_s: 0.1}}\ncoupling: {mode: implicit}\n" +
           kTrain,
       "run.timeouts.peer_s: value '0.1' is out of range"},
      {"run: {t_end_s: 1.0}\ncoupling: {mode: implicit}\n" + kTrain,
       "run.dt_s: missing required key 'dt_s'"},
      {kRun + "coupling: {mode: implicit}\nlaunch: {fluid: ''}\n" + kTrain,
       "launch.fluid: expected a non-empty string"},
      {kRun + "coupling: {mode: implicit}\ntrain: {cars: [{name: 'a b'}]}\n",
       "train.cars[0].name: 'a b' may contain only letters, digits, '_' and '-'"},
      {kRun + "coupling: {mode: implicit}\ncoupler: {}\n" + kTrain,
       "coupler: unknown key 'coupler'"},
  };
  for (const Bad& b : bad) {
    const std::string e = errorOf(b.text);
    EXPECT_NE(e.find(b.expected), std::string::npos)
        << "case:\n"
        << b.text << "expected: " << b.expected << "\ngot: " << e;
    // Every message starts with the file and the position of the offending key.
    EXPECT_EQ(e.rfind("case.yaml:", 0), 0u) << e;
  }
}

}  // namespace
}  // namespace railcosim::coupler::config
