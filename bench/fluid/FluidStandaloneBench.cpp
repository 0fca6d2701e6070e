// Wall time of the fluid model over the paper's standalone case (targets on one core at the
// default grid: issue 5 < 2 s, issue 18 < 1.5 s): train from 100 m before the entrance portal until
// the tail is 100 m past the exit, coupling step run.dt_s, through the FluidModel calls the coupler
// makes. No file output is timed. Usage: railcosim_fluid_bench [CASE.yaml] (default
// cases/paper/base.yaml).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "common/config/CaseDocument.hpp"
#include "fluid_node/app/MakeFluidModel.hpp"
#include "fluid_node/config/FluidCaseReader.hpp"

namespace {

using railcosim::fluid::config::FluidCase;

/// One passage; returns the wall time [s] and the number of flow sub-steps.
double passage(const FluidCase& fc, unsigned long long* substeps) {
  const auto start = std::chrono::steady_clock::now();
  auto model = railcosim::fluid::app::makeTunnelFluidModel(fc);
  const railcosim::core::KinematicsSet still(fc.spec.train.cars.size());
  const auto steps = static_cast<std::uint32_t>(fc.t_end_s / fc.dt_s + 0.5);
  double sink = 0.0;
  for (std::uint32_t n = 0; n < steps; ++n) {
    const railcosim::core::StepInfo step{n, 0, n * fc.dt_s, fc.dt_s};
    model->saveCheckpoint();
    model->restoreCheckpoint();
    model->setInputs(still);
    model->advance(step);
    sink += model->outputs()[0].force[2];
    model->acceptStep(step);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  *substeps = model->flow() ? model->flow()->state().substeps : 0;
  if (sink == 12345.678) std::printf(" ");  // keeps the loop observable
  return wall;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string path =
        argc > 1 ? argv[1] : std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/base.yaml";
    const FluidCase base =
        railcosim::fluid::config::readFluidCase(railcosim::config::CaseDocument::fromFile(path));
    const auto& tr = base.spec.train;
    std::printf("case %s: %zu cars, %.1f m/s, tunnel %.0f m, %.3f s simulated, dt %.4f s\n",
                path.c_str(), tr.cars.size(), tr.speed_m_s, base.spec.tunnel.length_m, base.t_end_s,
                base.dt_s);
    std::printf("%12s %8s %10s %12s %12s %s\n", "cell_size_m", "cells", "substeps", "best_wall_s",
                "median_s", "");
    std::vector<double> sizes{base.spec.numerics.cell_size_m};
    for (double s : {2.0, 1.0, 0.5}) {
      if (std::find(sizes.begin(), sizes.end(), s) == sizes.end()) sizes.push_back(s);
    }
    for (std::size_t g = 0; g < sizes.size(); ++g) {
      FluidCase fc = base;
      fc.spec.numerics.cell_size_m = sizes[g];
      std::vector<double> walls;
      unsigned long long substeps = 0;
      for (int r = 0; r < 3; ++r) walls.push_back(passage(fc, &substeps));
      std::sort(walls.begin(), walls.end());
      const auto cells = static_cast<long>(fc.spec.tunnel.length_m / sizes[g] + 0.5);
      std::printf("%12.2f %8ld %10llu %12.3f %12.3f %s\n", sizes[g], cells, substeps, walls[0],
                  walls[1], g == 0 ? "<- case default (target < 1.5 s)" : "");
    }
    // The cost of the 3D portal entry (fluid.portal_entry), same grid, same machine.
    FluidCase plain = base;
    plain.spec.portal_entry = railcosim::fluid::core::PortalEntryModel::None;
    std::vector<double> walls;
    unsigned long long substeps = 0;
    for (int r = 0; r < 3; ++r) walls.push_back(passage(plain, &substeps));
    std::sort(walls.begin(), walls.end());
    std::printf(
        "%12.2f %8ld %10llu %12.3f %12.3f %s\n", plain.spec.numerics.cell_size_m,
        static_cast<long>(plain.spec.tunnel.length_m / plain.spec.numerics.cell_size_m + 0.5),
        substeps, walls[0], walls[1], "<- same, fluid.portal_entry: none");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railcosim_fluid_bench: error: %s\n", e.what());
    return 1;
  }
}
