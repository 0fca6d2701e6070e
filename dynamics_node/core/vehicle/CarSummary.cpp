#include "dynamics_node/core/vehicle/CarSummary.hpp"

#include <ostream>

namespace railcosim::dynamics::vehicle {

void writeSummaryCsv(const std::vector<CarSummary>& summary, std::ostream& out) {
  out << "car,sperling_vertical_front,sperling_vertical_mid,sperling_vertical_rear,"
         "sperling_lateral_front,sperling_lateral_mid,sperling_lateral_rear,"
         "max_abs_az_mid_m_s2,rms_az_mid_m_s2,max_abs_ay_mid_m_s2,rms_ay_mid_m_s2,"
         "max_abs_z_m,max_abs_y_m,max_q_over_p,max_dp_over_p,"
         "bogie1_max_ay_m_s2,bogie1_stable,bogie2_max_ay_m_s2,bogie2_stable,"
         "max_wheelset_lateral_force_n,wheelset_lateral_limit_n,min_wheel_load_n,"
         "en14363_max_q_over_p_2m,en14363_max_wheelset_lateral_force_2m_n,"
         "en14363_max_dp_over_p_20hz,en14363_min_wheel_load_20hz_n\n";
  for (const auto& s : summary) {
    out << s.name;
    for (double w : s.sperlingVertical) out << ',' << w;
    for (double w : s.sperlingLateral) out << ',' << w;
    out << ',' << s.maxAbsVerticalAcc_m_s2 << ',' << s.rmsVerticalAcc_m_s2 << ','
        << s.maxAbsLateralAcc_m_s2 << ',' << s.rmsLateralAcc_m_s2 << ',' << s.maxAbsVerticalDisp_m
        << ',' << s.maxAbsLateralDisp_m << ',' << s.maxDerailmentQuotient << ','
        << s.maxUnloadingRatio;
    for (const auto& b : s.bogieStability) {
      out << ',' << b.maxFiltered_m_s2 << ',' << (b.stable ? 1 : 0);
    }
    out << ',' << s.maxWheelsetLateralForce_N << ',' << s.wheelsetLateralLimit_N << ','
        << s.minWheelLoad_N;
    out << ',' << s.derailmentQuotient2m << ',' << s.wheelsetLateralForce2m_N << ','
        << s.unloadingRatio20Hz << ',' << s.minWheelLoad20Hz_N;
    out << '\n';
  }
}

}  // namespace railcosim::dynamics::vehicle
