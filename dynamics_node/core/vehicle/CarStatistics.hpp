#pragma once

#include <array>
#include <string>
#include <vector>

#include "dynamics_node/core/vehicle/CarSummary.hpp"
#include "dynamics_node/core/vehicle/LateralStabilityMonitor.hpp"
#include "dynamics_node/core/vehicle/RunningStatistic.hpp"
#include "dynamics_node/core/vehicle/SafetyAssessment.hpp"
#include "dynamics_node/core/vehicle/SperlingWindows.hpp"

namespace railcosim::dynamics::vehicle {

/// The end-of-run indices of one car (CarSummary), streamed: add() one sample per accepted step,
/// summary() at any time. Memory is fixed at construction (one Sperling window per floor signal,
/// docs/vehicle.md §7), so it does not grow with the number of steps.
class CarStatistics {
 public:
  /// One accepted step of one car (the channels of TrainDynamicsModel, track frame).
  struct Sample {
    std::array<double, 3> floorAz_m_s2{}, floorAy_m_s2{};  ///< front, mid, rear floor point
    double bodyY_m = 0.0, bodyZ_m = 0.0;                   ///< car-body CG from the nominal
    std::array<double, 2> bogieAy_m_s2{};
    /// Per wheel, wheelset-major (ws1 left, ws1 right, ws2 left, …): rail-on-wheel forces [N].
    std::array<double, 8> lateral_N{}, vertical_N{};
  };
  /// Sperling window length [s] (docs/vehicle.md §7).
  static constexpr double kSperlingWindow_s = 10.0;

  /// staticWheelLoad_N: the 8 static vertical wheel loads, order as in Sample; speed_mps: the
  /// running speed (the 2 m sliding mean of the EN 14363 assessment, SafetyAssessment).
  CarStatistics(std::string name, double dt_s, const std::array<double, 8>& staticWheelLoad_N,
                double speed_mps);
  void add(const Sample& s);
  CarSummary summary() const;
  /// A new running speed: the EN 14363 2 m windows follow it (SafetyAssessment::setSpeed).
  void setSpeed(double speed_mps) { assessment_.setSpeed(speed_mps); }
  /// Restart: every streamed statistic, bit for bit (name and static loads come from the model).
  void saveState(core::StateWriter& out, const std::string& name) const;
  void restoreState(core::StateReader& in, const std::string& name);

 private:
  std::string name_;
  double dt_s_;
  std::array<double, 8> static_N_;
  std::vector<SperlingWindows> sperling_;  // vertical front, mid, rear, lateral front, mid, rear
  RunningStatistic az_, ay_, z_, y_;
  std::array<LateralStabilityMonitor, 2> bogie_;
  double maxQp_ = 0.0, maxDp_ = 0.0, maxH_ = 0.0;
  RunningStatistic wheelLoad_;
  SafetyAssessment assessment_;
};

}  // namespace railcosim::dynamics::vehicle
