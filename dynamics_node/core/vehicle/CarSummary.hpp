#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "dynamics_node/core/vehicle/RideIndices.hpp"

namespace railcosim::dynamics::vehicle {

/// End-of-run indices of one car (TrainDynamicsModel::summary()).
struct CarSummary {
  std::string name;
  std::array<double, 3> sperlingVertical{}, sperlingLateral{};     ///< front, mid, rear floor
  double maxAbsVerticalAcc_m_s2 = 0.0, rmsVerticalAcc_m_s2 = 0.0;  ///< mid-car floor
  double maxAbsLateralAcc_m_s2 = 0.0, rmsLateralAcc_m_s2 = 0.0;
  double maxAbsVerticalDisp_m = 0.0, maxAbsLateralDisp_m = 0.0;  ///< car-body CG
  double maxDerailmentQuotient = 0.0, maxUnloadingRatio = 0.0;   ///< Q/P, ΔP/P over the 8 wheels
  /// Largest |Q_left + Q_right| of a wheelset [N] and its Prud'homme limit 10 kN + P0/3, P0 the
  /// static axle load (EN 14363 §7.6 / GB/T 5599 wheelset lateral force limit) [N].
  double maxWheelsetLateralForce_N = 0.0, wheelsetLateralLimit_N = 0.0;
  double minWheelLoad_N = 0.0;  ///< smallest vertical wheel load P over the 8 wheels [N]
  /// The same quantities as a track test assesses them (EN 14363, SafetyAssessment): forces
  /// low-pass filtered at 20 Hz; Y/Q and ΣY as 2 m sliding means; maxima over the run.
  double derailmentQuotient2m = 0.0, wheelsetLateralForce2m_N = 0.0;
  double unloadingRatio20Hz = 0.0, minWheelLoad20Hz_N = 0.0;
  std::array<RideIndices::Stability, 2> bogieStability{};
};

/// Writes the summary table (header + one row per car) as CSV.
void writeSummaryCsv(const std::vector<CarSummary>& summary, std::ostream& out);

}  // namespace railcosim::dynamics::vehicle
