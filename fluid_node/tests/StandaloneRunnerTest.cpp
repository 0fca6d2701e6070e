// Standalone mode (issue 5 item 4): the CSV files, their columns and the initial open-air loads.
#include "fluid_node/app/StandaloneRunner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/config/CaseDocument.hpp"
#include "common/config/CaseOverrides.hpp"
#include "fluid_node/config/FluidCaseReader.hpp"

namespace railcosim::fluid::app {
namespace {

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

config::FluidCase shortPaperCase(double tEnd) {
  std::ifstream in(std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/base.yaml");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = railcosim::config::applyOverrides(
      ss.str(), "base.yaml",
      {"run.t_end_s=" + std::to_string(tEnd), "train.nose_start_x_m=-2.0",
       "fluid.portal_entry=none", "fluid.wave_diagram.interval_s=0.01"});
  return config::readFluidCase(railcosim::config::CaseDocument::fromText(text, "base.yaml"));
}

TEST(StandaloneRunnerTest, WritesProbesLoadsAndWaveDiagram) {
  const config::FluidCase fc = shortPaperCase(0.2);
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "fluid_standalone";
  std::filesystem::remove_all(dir);
  const StandaloneResult r = runStandalone(fc, dir.string());
  EXPECT_EQ(r.steps, 200u);

  const auto probes = readCsv(dir / "probes.csv");
  ASSERT_EQ(probes.size(), 202u);  // header, t = 0, 200 steps
  const std::vector<std::string> probeHeader{"time_s",      "tunnel_50m", "tunnel_240m",
                                             "tunnel_430m", "head_nose",  "head_hb",
                                             "middle_mid",  "tail_body"};
  EXPECT_EQ(probes[0], probeHeader);
  EXPECT_DOUBLE_EQ(std::stod(probes.back()[0]), 0.2);
  // The compression wave front (rising to ≈ 2.7 kPa over the nose's 0.07 s entry) has reached
  // x = 50 m by t = 0.2 s.
  EXPECT_GT(std::stod(probes.back()[1]), 500.0);
  // Nose-tip stagnation pressure in open air at t = 0: ½ρU².
  const double q = 0.5 * fc.spec.atmosphere.density() * 100.0 * 100.0;
  EXPECT_NEAR(std::stod(probes[1][4]), q, 1e-6 * q);

  const auto loads = readCsv(dir / "loads.csv");
  ASSERT_EQ(loads.size(), 202u);
  ASSERT_EQ(loads[0].size(), 19u);
  EXPECT_EQ(loads[0][1], "head_fx_n");
  EXPECT_EQ(loads[0][6], "head_mz_nm");
  EXPECT_EQ(loads[0][18], "tail_mz_nm");
  // Initial head-car drag in open air: −q A C_D (paper Table 2 coefficient from the case).
  EXPECT_NEAR(std::stod(loads[1][1]), -q * 11.2 * 0.086, 1e-6 * q);

  const auto xt = readCsv(dir / "pressure_xt.csv");
  ASSERT_GE(xt.size(), 21u);  // header + rows every 0.01 s from 0 to 0.2 s
  EXPECT_EQ(xt[0][0], "time_s");
  EXPECT_EQ(xt[0].size(), 97u);                 // 480 m / 5 m spacing + time column
  EXPECT_DOUBLE_EQ(std::stod(xt[0][1]), 2.75);  // centre of the first sampled 0.5 m cell
  const auto path = readCsv(dir / "train_path.csv");
  EXPECT_EQ(path[0], (std::vector<std::string>{"time_s", "nose_x_m", "tail_x_m"}));
  EXPECT_NEAR(std::stod(path.back()[1]), -2.0 + 100.0 * 0.2, 1e-9);
}

}  // namespace
}  // namespace railcosim::fluid::app
