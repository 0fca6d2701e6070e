#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "dynamics_node/config/DynamicsCase.hpp"
#include "dynamics_node/core/vehicle/ModalAnalysis.hpp"
#include "dynamics_node/core/vehicle/TrainDynamicsModel.hpp"

namespace railcosim::dynamics::app {

struct StandaloneResult {
  long steps = 0;
  double wall_s = 0.0;
  std::vector<vehicle::CarSummary> summary;
};

/// The no-wind-load case: the train on the case's irregularities without aerodynamic loads,
/// coupling steps of run.dt_s up to run.t_end_s through the same DynamicsModel calls the coupler
/// makes. Writes to outDir: `<car>.csv` per car (time_s and the car's channels, see
/// TrainDynamicsModel::channelCatalog) and `summary.csv` (Sperling indices, maxima, stability).
StandaloneResult runStandalone(const config::DynamicsCase& dc, const std::string& outDir);

/// Linearised modes about the equilibrium at the case speed: printed as a table (modes below
/// maxPrint_Hz) and written as CSV (all modes) to csvPath.
std::vector<vehicle::Mode> runModal(const config::DynamicsCase& dc, const std::string& csvPath,
                                    std::ostream& table, double maxPrint_Hz = 30.0);

}  // namespace railcosim::dynamics::app
