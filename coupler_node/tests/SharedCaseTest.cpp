// The shared sections are declared once (CaseSchema) and read alike by every node (issue #13).
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "common/config/CaseDocument.hpp"
#include "common/config/CaseSchema.hpp"
#include "common/config/ConfigError.hpp"
#include "common/config/SharedCaseReader.hpp"
#include "coupler_node/config/CouplerConfigReader.hpp"
#include "coupler_node/config/WholeCaseCheck.hpp"
#include "dynamics_node/config/DynamicsCaseReader.hpp"
#include "examples/verification/VerificationConfigReader.hpp"
#include "fluid_node/config/FluidCaseReader.hpp"

namespace railcosim::coupler::config {
namespace {

std::string paperCase() {
  const std::string dir = std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/";
  return railcosim::config::CaseDocument::fromFile(dir + "coupled_implicit.yaml").text();
}

using Reader = std::function<void(const railcosim::config::CaseDocument&)>;

struct NamedReader {
  std::string node;
  Reader read;
};

std::vector<NamedReader> everyReader() {
  return {
      {"coupler", [](const railcosim::config::CaseDocument& d) { readCouplerSettings(d); }},
      {"coupler --check",
       [](const railcosim::config::CaseDocument& d) { WholeCaseCheck::run(d, {}); }},
      {"fluid", [](const railcosim::config::CaseDocument& d) { fluid::config::readFluidCase(d); }},
      {"dynamics",
       [](const railcosim::config::CaseDocument& d) { dynamics::config::readDynamicsCase(d); }},
  };
}

std::string errorOf(const Reader& r, const std::string& text) {
  try {
    r(railcosim::config::CaseDocument::fromText(text, "case.yaml"));
  } catch (const railcosim::config::ConfigError& e) {
    return e.what();
  }
  return "";
}

/// A small self-contained case every reader of this build accepts, with `cars` and extra text.
std::string smallCase(const std::string& cars, const std::string& runDt = "0.01") {
  const std::string dir = std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/";
  std::ifstream in(dir + "vehicle_crh3.yaml");
  std::stringstream vehicle;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    vehicle << "    " << line << "\n";
  }
  return "run: {t_end_s: 0.1, dt_s: " + runDt +
         "}\n"
         "coupling: {mode: implicit}\n"
         "train:\n  speed_m_s: 100.0\n  nose_start_x_m: -100.0\n  area_m2: 11.2\n"
         "  perimeter_m: 12.0\n  nose_length_m: 7.0\n  tail_length_m: 7.0\n"
         "  nose_loss_coefficient: 0.02\n  skin_friction_coefficient: 0.003\n"
         "  cars:\n" +
         cars +
         "tunnel: {length_m: 480.0, area_m2: 70.0, perimeter_m: 30.5, roughness_m: 0.004}\n"
         "fluid: {model: tunnel1d, cell_size_m: 1.0}\n"
         "dynamics:\n  irregularity: {source: none}\n  vehicle:\n" +
         vehicle.str();
}

const std::string kCars =
    "    - {name: head, length_m: 25.675}\n    - {name: middle, length_m: 24.775}\n"
    "    - {name: tail, length_m: 25.675}\n";

TEST(SharedCase, TheSmallCaseIsAcceptedByEveryReader) {
  for (const auto& r : everyReader()) EXPECT_EQ(errorOf(r.read, smallCase(kCars)), "") << r.node;
}

TEST(SharedCase, AnUnknownKeyInsideTrainCarsIsRefusedByEveryReader) {
  const std::string cars =
      "    - {name: head, length_m: 25.675}\n    - {name: middle, lenght_m: 24.775}\n"
      "    - {name: tail, length_m: 25.675}\n";
  for (const auto& r : everyReader()) {
    const std::string e = errorOf(r.read, smallCase(cars));
    EXPECT_NE(e.find("train.cars[1].lenght_m: unknown key 'lenght_m'; allowed here: length_m, "
                     "name"),
              std::string::npos)
        << r.node << ": " << e;
  }
  const std::string verification =
      "run: {t_end_s: 1, dt_s: 0.1}\ncoupling: {mode: implicit}\n"
      "train: {cars: [{name: b0, lenght_m: 3}]}\nverification: {mass: [1, 1, 1, 1, 1, 1], "
      "forcing_frequency_hz: 1}\n";
  std::string e;
  try {
    verification::readVerificationSettings(verification, "v.yaml");
  } catch (const railcosim::config::ConfigError& ex) {
    e = ex.what();
  }
  EXPECT_NE(e.find("train.cars[0].lenght_m: unknown key"), std::string::npos) << e;
}

TEST(SharedCase, SharedBoundsAreTheSameInEveryReader) {
  // 160 m/s (576 km/h) is inside the schema's (0, 200]: every reader accepts it (the dynamics
  // node used to stop at 150 m/s, the simple node allowed 0).
  std::string fast = smallCase(kCars);
  fast.replace(fast.find("speed_m_s: 100.0"), 16, "speed_m_s: 160.0");
  for (const auto& r : everyReader()) EXPECT_EQ(errorOf(r.read, fast), "") << r.node;
  std::string tooFast = smallCase(kCars);
  tooFast.replace(tooFast.find("speed_m_s: 100.0"), 16, "speed_m_s: 250.0");
  for (const auto& r : everyReader()) {
    EXPECT_NE(errorOf(r.read, tooFast)
                  .find("train.speed_m_s: value '250.0' is out of range; allowed: a number in "
                        "(0, 200]"),
              std::string::npos)
        << r.node;
  }
}

/// The case with its first line (the run section) replaced.
std::string withRun(const std::string& text, const std::string& run) {
  return run + text.substr(text.find('\n'));
}

TEST(SharedCase, ANodesTighterLimitNamesTheNodeAndCouplerCheckFindsIt) {
  // run.dt_s = 0.5 is inside the schema's (0, 1]; dynamics_node takes at most 0.1 s and says so,
  // and coupler --check, which runs the dynamics reader, refuses the case with the same words.
  const std::string text = withRun(smallCase(kCars), "run: {t_end_s: 1.0, dt_s: 0.5}");
  const std::string dyn = errorOf(everyReader()[3].read, text);
  EXPECT_NE(dyn.find("case.yaml:1:27: run.dt_s: value 0.5"), std::string::npos) << dyn;
  EXPECT_NE(dyn.find("dynamics_node"), std::string::npos) << dyn;
  EXPECT_EQ(errorOf(everyReader()[1].read, text), dyn);
  // The coupler's own settings accept it: that is why --check runs every node's reader.
  EXPECT_EQ(errorOf(everyReader()[0].read, text), "");
  EXPECT_EQ(errorOf(everyReader()[3].read, withRun(text, "run: {t_end_s: 1.0, dt_s: 0.1}")), "");
}

TEST(SharedCase, UnknownKeysInEveryNestedSharedSectionAreRefusedByEveryNode) {
  const std::vector<std::pair<std::string, std::string>> typos = {
      {"tunnel: {length_m: 480.0,", "tunnel: {lenght_m: 1, length_m: 480.0,"},
      {"coupling: {mode: implicit}", "coupling: {mode: implicit, iqn_ils: {max_colums: 3}}"},
      {"run: {t_end_s: 0.1,", "run: {timeouts: {startup: 3}, t_end_s: 0.1,"},
  };
  for (const auto& [from, to] : typos) {
    std::string text = smallCase(kCars);
    text.replace(text.find(from), from.size(), to);
    for (const auto& r : everyReader()) {
      const std::string e = errorOf(r.read, text);
      EXPECT_NE(e.find("unknown key"), std::string::npos) << r.node << " / " << to << ": " << e;
    }
  }
}

TEST(SharedCase, PaperCaseReadsToTheSameValuesEverywhere) {
  const auto doc = railcosim::config::CaseDocument::fromText(paperCase(), "paper");
  const auto shared = railcosim::config::SharedCaseReader::read(doc);
  const auto fc = fluid::config::readFluidCase(doc);
  const auto dc = dynamics::config::readDynamicsCase(doc);
  const auto cs = readCouplerSettings(doc);
  EXPECT_DOUBLE_EQ(*shared.train.speed_m_s, 100.0);
  EXPECT_DOUBLE_EQ(fc.spec.train.speed_m_s, 100.0);
  EXPECT_DOUBLE_EQ(dc.train.speed_mps, 100.0);
  EXPECT_DOUBLE_EQ(fc.dt_s, 0.001);
  EXPECT_DOUBLE_EQ(dc.dt_s, 0.001);
  EXPECT_DOUBLE_EQ(cs.dt_s, 0.001);
  EXPECT_EQ(cs.steps(), 7562u);
  EXPECT_EQ(shared.run.steps, 7562u);
  ASSERT_EQ(dc.train.cars.size(), 3u);
  EXPECT_DOUBLE_EQ(dc.train.cars[1].length_m, 24.775);
  EXPECT_DOUBLE_EQ(fc.spec.train.cars[1].length_m, 24.775);
}

TEST(CaseSchemaDoc, CaseFormatMdHoldsTheGeneratedSchema) {
  std::ifstream in(std::string(RAILCOSIM_SOURCE_DIR) + "/docs/case-format.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string generated = railcosim::config::CaseSchema::markdown();
  EXPECT_NE(doc.find(generated), std::string::npos)
      << "docs/case-format.md is out of date: replace its schema part with the output of "
         "`build/bin/coupler_node --print-schema`";
}

TEST(CaseSchemaDoc, EveryKeyHasAMeaningAndEveryDefaultIsAllowed) {
  for (const auto& k : railcosim::config::CaseSchema::keys()) {
    EXPECT_FALSE(k.meaning.empty()) << k.path;
    if (k.kind == railcosim::config::CaseKey::Kind::Number && !k.required &&
        k.defaultNote.empty()) {
      EXPECT_TRUE(k.bounds.contains(k.defaultNumber)) << k.path;
    }
    if (k.kind == railcosim::config::CaseKey::Kind::Integer && !k.required) {
      EXPECT_GE(k.defaultInt, k.minInt) << k.path;
      EXPECT_LE(k.defaultInt, k.maxInt) << k.path;
    }
  }
}

}  // namespace
}  // namespace railcosim::coupler::config
