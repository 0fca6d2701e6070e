// Validation of the fluid node's case sections: every error names the YAML path and line, the
// value and what is allowed (design §1, style.md §3).
#include "fluid_node/config/FluidCaseReader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/config/CaseOverrides.hpp"

namespace railcosim::fluid::config {
namespace {

std::string paperText() {
  std::ifstream in(std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/base.yaml");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

FluidCase readText(const std::string& text) {
  return readFluidCase(railcosim::config::CaseDocument::fromText(text, "case.yaml"));
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

/// The error of reading text; empty if it was accepted.
std::string errorOf(const std::string& text) {
  try {
    readText(text);
  } catch (const railcosim::config::ConfigError& e) {
    return e.what();
  }
  return {};
}

TEST(FluidCaseReaderTest, AirshaftsAreReadAndChecked) {
  EXPECT_TRUE(readText(paperText()).spec.airshafts.empty());
  const std::string probes = "  probes:\n";
  const std::string shaft =
      "    - {x_m: 200.0, area_m2: 5.94, perimeter_m: 8.64, length_m: 25.0, roughness_m: 0.003}\n";
  const FluidCase one = readText(replaced(paperText(), probes, "  airshafts:\n" + shaft + probes));
  ASSERT_EQ(one.spec.airshafts.size(), 1u);
  EXPECT_DOUBLE_EQ(one.spec.airshafts[0].x_m, 200.0);
  EXPECT_DOUBLE_EQ(one.spec.airshafts[0].loss_out, 1.5);  // documented default
  const std::string outside = errorOf(
      replaced(paperText(), probes,
               "  airshafts:\n    - {x_m: 0.5, area_m2: 5.94, perimeter_m: 8.64, length_m: 25.0, "
               "roughness_m: 0.003}\n" +
                   probes));
  EXPECT_NE(outside.find("fluid.airshafts[0].x_m"), std::string::npos) << outside;
  EXPECT_NE(outside.find("inside the tunnel"), std::string::npos) << outside;
  const std::string unordered = errorOf(replaced(
      paperText(), probes,
      "  airshafts:\n" + shaft +
          "    - {x_m: 100.0, area_m2: 5.94, perimeter_m: 8.64, length_m: 25.0, roughness_m: "
          "0.003}\n" +
          probes));
  EXPECT_NE(unordered.find("fluid.airshafts[1].x_m"), std::string::npos) << unordered;
  const std::string unknown = errorOf(
      replaced(paperText(), probes,
               "  airshafts:\n    - {x_m: 200.0, area_m2: 5.94, perimeter_m: 8.64, length_m: 25.0, "
               "roughness_m: 0.003, height_m: 3}\n" +
                   probes));
  EXPECT_NE(unknown.find("height_m"), std::string::npos) << unknown;
  // Shaft probes need a shaft, and a depth inside it.
  const std::string noShaft = errorOf(replaced(
      paperText(), probes, probes + "    shaft:\n      - {name: s1, shaft: 0, depth_m: 5}\n"));
  EXPECT_NE(noShaft.find("fluid.probes.shaft[0].shaft"), std::string::npos) << noShaft;
  const std::string deep =
      errorOf(replaced(paperText(), probes,
                       "  airshafts:\n" + shaft + probes +
                           "    shaft:\n      - {name: s1, shaft: 0, depth_m: 30}\n"));
  EXPECT_NE(deep.find("fluid.probes.shaft[0].depth_m"), std::string::npos) << deep;
  const FluidCase withProbe =
      readText(replaced(paperText(), probes,
                        "  airshafts:\n" + shaft + probes +
                            "    shaft:\n      - {name: s1, shaft: 0, depth_m: 5}\n"));
  ASSERT_EQ(withProbe.spec.shaft_probes.size(), 1u);
  EXPECT_DOUBLE_EQ(withProbe.spec.shaft_probes[0].depth_m, 5.0);
}

TEST(FluidCaseReaderTest, WallFrictionDefaultsToVardyBrownAndIsChecked) {
  EXPECT_EQ(readText(paperText()).spec.wall_friction.unsteady,
            core::UnsteadyFrictionModel::VardyBrown);
  const std::string probes = "  probes:\n";
  const FluidCase off =
      readText(replaced(paperText(), probes, "  wall_friction: {unsteady: none}\n" + probes));
  EXPECT_EQ(off.spec.wall_friction.unsteady, core::UnsteadyFrictionModel::None);
  const std::string bad =
      errorOf(replaced(paperText(), probes, "  wall_friction: {unsteady: zielke}\n" + probes));
  EXPECT_NE(bad.find("fluid.wall_friction.unsteady"), std::string::npos) << bad;
  EXPECT_NE(bad.find("vardy_brown"), std::string::npos) << bad;
  const std::string low =
      errorOf(replaced(paperText(), probes, "  wall_friction: {reynolds_number: 100}\n" + probes));
  EXPECT_NE(low.find("fluid.wall_friction.reynolds_number"), std::string::npos) << low;
  const std::string unknown = errorOf(
      replaced(paperText(), probes, "  wall_friction: {unsteady: none, c_star: 1}\n" + probes));
  EXPECT_NE(unknown.find("c_star"), std::string::npos) << unknown;
}

TEST(FluidCaseReaderTest, PortalEntryDefaultsToHoweAndIsChecked) {
  EXPECT_EQ(readText(paperText()).spec.portal_entry, core::PortalEntryModel::Howe);
  const std::string probes = "  probes:\n";
  const FluidCase off = readText(replaced(paperText(), probes, "  portal_entry: none\n" + probes));
  EXPECT_EQ(off.spec.portal_entry, core::PortalEntryModel::None);
  const FluidCase on = readText(replaced(paperText(), probes, "  portal_entry: howe\n" + probes));
  EXPECT_EQ(on.spec.portal_entry, core::PortalEntryModel::Howe);
  const std::string bad =
      errorOf(replaced(paperText(), probes, "  portal_entry: flared\n" + probes));
  EXPECT_NE(bad.find("fluid.portal_entry"), std::string::npos) << bad;
  EXPECT_NE(bad.find("howe"), std::string::npos) << bad;
  EXPECT_NE(bad.find("none"), std::string::npos) << bad;
  // The 3D entry is felt 6 tunnel radii (28.3 m in the paper's 70 m² tunnel) ahead of the nose.
  const std::string start = "  nose_start_x_m: -100.0";
  const std::string close = errorOf(replaced(paperText(), start, "  nose_start_x_m: -20.0"));
  EXPECT_NE(close.find("fluid.portal_entry"), std::string::npos) << close;
  EXPECT_NE(close.find("train.nose_start_x_m"), std::string::npos) << close;
  EXPECT_NE(close.find("28.3 m"), std::string::npos) << close;
  EXPECT_EQ(errorOf(replaced(replaced(paperText(), start, "  nose_start_x_m: -20.0"), probes,
                             "  portal_entry: none\n" + probes)),
            "");
}

TEST(FluidCaseReaderTest, ReadsThePaperCase) {
  const FluidCase fc = readText(paperText());
  EXPECT_DOUBLE_EQ(fc.dt_s, 0.001);
  EXPECT_EQ(fc.spec.environment, core::EnvironmentKind::Tunnel1d);
  EXPECT_DOUBLE_EQ(fc.spec.train.speed_m_s, 100.0);
  ASSERT_EQ(fc.spec.train.cars.size(), 3u);
  EXPECT_EQ(fc.spec.train.cars[2].name, "tail");
  EXPECT_DOUBLE_EQ(fc.spec.tunnel.area_m2, 70.0);
  EXPECT_DOUBLE_EQ(fc.spec.numerics.cell_size_m, 0.5);
  EXPECT_EQ(fc.spec.tunnel_probes.size(), 3u);
  EXPECT_EQ(fc.spec.train_probes.size(), 4u);
  EXPECT_DOUBLE_EQ(fc.spec.train_probes[0].stagnation_cp, 1.0);
  ASSERT_EQ(fc.spec.loads.cars.size(), 3u);
  EXPECT_LT(fc.spec.loads.cars[0].lift_open, 0.0);
  EXPECT_GT(fc.spec.loads.cars[2].lift_open, 0.0);
  EXPECT_FALSE(fc.spec.loads.buffeting.enabled);
}

TEST(FluidCaseReaderTest, CaseFilesWithExtendsRead) {
  for (const char* name : {"fluid_standalone.yaml", "open_air_fluid.yaml"}) {
    const auto doc = railcosim::config::CaseDocument::fromFile(std::string(RAILCOSIM_SOURCE_DIR) +
                                                               "/cases/paper/" + name);
    EXPECT_NO_THROW(readFluidCase(doc)) << name;
  }
}

TEST(FluidCaseReaderTest, OpenAirNeedsNoTunnel) {
  std::string text = paperText();
  text = text.substr(0, text.find("tunnel:\n")) + text.substr(text.find("fluid:\n"));
  text = replaced(text, "model: tunnel1d", "model: open_air");
  const FluidCase fc = readText(text);
  EXPECT_EQ(fc.spec.environment, core::EnvironmentKind::OpenAir);
  // Airshafts without a tunnel are an error naming the key, not silently dropped.
  const std::string shafts = errorOf(
      replaced(text, "  probes:\n",
               "  airshafts:\n    - {x_m: 200.0, area_m2: 5.94, perimeter_m: 8.64, length_m: 25.0, "
               "roughness_m: 0.003}\n  probes:\n"));
  EXPECT_NE(shafts.find("fluid.airshafts"), std::string::npos) << shafts;
  EXPECT_NE(shafts.find("tunnel"), std::string::npos) << shafts;
}

struct BadCase {
  std::string what;
  std::string text;
  std::vector<std::string> mustContain;
};

TEST(FluidCaseReaderTest, RejectsMalformedSectionsWithClearMessages) {
  const std::string base = paperText();
  using railcosim::config::applyOverrides;
  const std::vector<BadCase> cases{
      {"negative cell size",
       applyOverrides(base, "base", {"fluid.cell_size_m=-1"}),
       {"fluid.cell_size_m", "-1", "allowed"}},
      {"unknown model",
       applyOverrides(base, "base", {"fluid.model=tunnel3d"}),
       {"fluid.model", "tunnel3d", "tunnel1d, open_air"}},
      {"typo in a key",
       replaced(base, "roughness_m:", "roughnes_m:"),
       {"tunnel.roughness_m", "roughnes_m"}},
      {"unknown key",
       replaced(base, "  cfl: 0.8", "  cfl: 0.8\n  colour: red"),
       {"fluid.colour", "unknown key", "cell_size_m"}},
      {"missing key",
       replaced(base, "  perimeter_m: 12.0", "  # removed"),
       {"train.perimeter_m", "missing"}},
      {"wrong type",
       applyOverrides(base, "base", {"train.speed_m_s=fast"}),
       {"train.speed_m_s", "'fast'"}},
      {"blockage too large",
       applyOverrides(base, "base", {"train.area_m2=45"}),
       {"tunnel.area_m2", "blockage"}},
      {"nose longer than the head car",
       applyOverrides(base, "base", {"train.nose_length_m=30"}),
       {"train.nose_length_m", "head car"}},
      {"probe on a car that does not exist",
       applyOverrides(base, "base", {"fluid.probes.train=[{name: p, car: 5, x_m: 1}]"}),
       {"fluid.probes.train[0].car", "5", "[0, 2]"}},
      {"probe outside the tunnel",
       applyOverrides(base, "base", {"fluid.probes.tunnel=[{name: p, x_m: 500}]"}),
       {"fluid.probes.tunnel[0].x_m", "500"}},
      {"duplicate probe names",
       applyOverrides(base, "base", {"fluid.probes.tunnel=[{name: p, x_m: 5}, {name: p, x_m: 6}]"}),
       {"fluid.probes.tunnel[1].name", "duplicate"}},
      {"load coefficients for two of three cars",
       applyOverrides(base, "base", {"fluid.loads.cars=[{lift_open: 0.1}, {lift_open: 0.1}]"}),
       {"fluid.loads.cars", "between 3 and 3"}},
      {"coefficients listed under the wrong car",
       replaced(base, "- name: middle", "- name: midle"),
       {"fluid.loads.cars[1].name", "midle", "middle"}},
      {"zero time step", applyOverrides(base, "base", {"run.dt_s=0"}), {"run.dt_s", "0"}},
      {"CFL above one", applyOverrides(base, "base", {"fluid.cfl=1.5"}), {"fluid.cfl", "1.5"}},
  };
  const std::regex located("case\\.yaml:[0-9]+:[0-9]+: ");
  for (const BadCase& c : cases) {
    const std::string err = errorOf(c.text);
    ASSERT_FALSE(err.empty()) << c.what << " was accepted";
    EXPECT_TRUE(std::regex_search(err, located)) << c.what << ": " << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << c.what << ": one line expected";
    for (const auto& s : c.mustContain) {
      EXPECT_NE(err.find(s), std::string::npos) << c.what << ": '" << s << "' missing in: " << err;
    }
  }
}

}  // namespace
}  // namespace railcosim::fluid::config
