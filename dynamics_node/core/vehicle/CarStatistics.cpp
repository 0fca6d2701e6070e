#include "dynamics_node/core/vehicle/CarStatistics.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace railcosim::dynamics::vehicle {

CarStatistics::CarStatistics(std::string name, double dt_s,
                             const std::array<double, 8>& staticWheelLoad_N, double speed_mps)
    : name_(std::move(name)),
      dt_s_(dt_s),
      static_N_(staticWheelLoad_N),
      bogie_{LateralStabilityMonitor(dt_s), LateralStabilityMonitor(dt_s)},
      assessment_(dt_s, speed_mps, staticWheelLoad_N) {
  for (int k = 0; k < 6; ++k) {
    sperling_.emplace_back(
        dt_s, kSperlingWindow_s,
        k < 3 ? RideIndices::Direction::Vertical : RideIndices::Direction::Lateral);
  }
}

void CarStatistics::add(const Sample& s) {
  for (std::size_t k = 0; k < 3; ++k) {
    sperling_[k].add(s.floorAz_m_s2[k]);
    sperling_[3 + k].add(s.floorAy_m_s2[k]);
  }
  az_.add(s.floorAz_m_s2[1]);
  ay_.add(s.floorAy_m_s2[1]);
  z_.add(s.bodyZ_m);
  y_.add(s.bodyY_m);
  for (std::size_t b = 0; b < 2; ++b) bogie_[b].add(s.bogieAy_m_s2[b]);
  for (std::size_t w = 0; w < 8; ++w) {
    const double P = s.vertical_N[w];
    maxQp_ = std::max(maxQp_, std::fabs(s.lateral_N[w]) / std::max(P, 1.0));
    maxDp_ = std::max(maxDp_, (static_N_[w] - P) / static_N_[w]);
    wheelLoad_.add(P);
  }
  for (std::size_t ws = 0; ws < 4; ++ws) {
    maxH_ = std::max(maxH_, std::fabs(s.lateral_N[2 * ws] + s.lateral_N[2 * ws + 1]));
  }
  assessment_.add(s.lateral_N, s.vertical_N);
}

CarSummary CarStatistics::summary() const {
  CarSummary out;
  out.name = name_;
  if (az_.count() < 16) return out;  // too short for any index
  for (std::size_t k = 0; k < 3; ++k) {
    out.sperlingVertical[k] = sperling_[k].result();
    out.sperlingLateral[k] = sperling_[3 + k].result();
  }
  out.maxAbsVerticalAcc_m_s2 = az_.maxAbs();
  out.rmsVerticalAcc_m_s2 = az_.rmsAboutMean();
  out.maxAbsLateralAcc_m_s2 = ay_.maxAbs();
  out.rmsLateralAcc_m_s2 = ay_.rmsAboutMean();
  out.maxAbsVerticalDisp_m = z_.maxAbs();
  out.maxAbsLateralDisp_m = y_.maxAbs();
  out.maxDerailmentQuotient = maxQp_;
  out.maxUnloadingRatio = maxDp_;
  out.maxWheelsetLateralForce_N = maxH_;
  double limit = 1e300;
  for (std::size_t ws = 0; ws < 4; ++ws) {
    // Prud'homme: 10 kN + P0/3, P0 the static axle load.
    limit = std::min(limit, 10e3 + (static_N_[2 * ws] + static_N_[2 * ws + 1]) / 3.0);
  }
  out.wheelsetLateralLimit_N = limit;
  out.minWheelLoad_N = wheelLoad_.min();
  const SafetyAssessment::Result a = assessment_.result();
  out.derailmentQuotient2m = a.derailmentQuotient2m;
  out.wheelsetLateralForce2m_N = a.wheelsetLateralForce2m_N;
  out.unloadingRatio20Hz = a.unloadingRatio;
  out.minWheelLoad20Hz_N = a.minWheelLoad_N;
  for (std::size_t b = 0; b < 2; ++b) out.bogieStability[b] = bogie_[b].result();
  return out;
}

void CarStatistics::saveState(core::StateWriter& out, const std::string& name) const {
  for (std::size_t i = 0; i < sperling_.size(); ++i) {
    sperling_[i].saveState(out, name + ".sperling" + std::to_string(i));
  }
  az_.saveState(out, name + ".az");
  ay_.saveState(out, name + ".ay");
  z_.saveState(out, name + ".z");
  y_.saveState(out, name + ".y");
  bogie_[0].saveState(out, name + ".bogie1");
  bogie_[1].saveState(out, name + ".bogie2");
  out.put(name + ".maxima", std::vector<double>{maxQp_, maxDp_, maxH_});
  wheelLoad_.saveState(out, name + ".wheel_load");
  assessment_.saveState(out, name + ".en14363");
}

void CarStatistics::restoreState(core::StateReader& in, const std::string& name) {
  for (std::size_t i = 0; i < sperling_.size(); ++i) {
    sperling_[i].restoreState(in, name + ".sperling" + std::to_string(i));
  }
  az_.restoreState(in, name + ".az");
  ay_.restoreState(in, name + ".ay");
  z_.restoreState(in, name + ".z");
  y_.restoreState(in, name + ".y");
  bogie_[0].restoreState(in, name + ".bogie1");
  bogie_[1].restoreState(in, name + ".bogie2");
  const std::vector<double> m = in.numbers(name + ".maxima", 3);
  maxQp_ = m[0];
  maxDp_ = m[1];
  maxH_ = m[2];
  wheelLoad_.restoreState(in, name + ".wheel_load");
  assessment_.restoreState(in, name + ".en14363");
}

}  // namespace railcosim::dynamics::vehicle
