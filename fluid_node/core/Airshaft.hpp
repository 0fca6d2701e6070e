#pragma once

#include <cstddef>
#include <vector>

#include "fluid_node/core/FluidSpec.hpp"

namespace railcosim::fluid::core {

/// The plane waves in an airshaft at the end of each sub-step, oldest first (kept for one return
/// time 2 L_eff / c): up_pa the wave f leaving the foot upwards, down_pa the wave G leaving the
/// top downwards [Pa, gauge].
struct AirshaftWaveHistory {
  std::vector<double> time_s;
  std::vector<double> up_pa;
  std::vector<double> down_pa;
};

/// A shaft from the tunnel roof to the open air, as a linear acoustic line with its losses at
/// the end where the air enters it (docs/fluid.md §1).
///
/// In the shaft (area A_s, length L_eff = L + δ, δ the end corrections of both ends, z up from
/// the foot) the gauge pressure is p = f(t − z/c) + G(t − (L_eff − z)/c): f leaves the foot, G
/// the top. Each end relates its outgoing wave to the arriving one through the local velocity v
/// (positive upwards), ρ_a c v = (up-going) − (down-going), and its pressure condition: air that
/// enters loses K·½ρv² (K = loss_out + λ_s L/D_s at the foot, loss_in + λ_s L/D_s at the top;
/// the velocity head of the jet leaving at the other end is in K), air that leaves as a jet
/// keeps the static pressure of where it goes. Foot: p_j − p_atm − K_out ½ρ_j v² = f + g for
/// v ≥ 0, p_j − p_atm = f + g for v < 0, g(t) = G(t − L_eff/c); top: F + G = 0 for v ≥ 0,
/// F + G = −K_in ½ρ_a v² for v < 0, F(t) = f(t − L_eff/c) — one quadratic per end. At low frequency
/// this is the air column's inertia ρL_eff/A_s, at a steep front the branch's resistance ρc/A_s (a
/// step p_i passing a loss-free shaft is transmitted as 2A_t/(2A_t + A_s)·p_i at first and decays
/// with 2A_t L_eff/(A_s c)). The tunnel cells under the opening [x − r, x + r]
/// (r = √(A_s/π)) lose (gain) the mass flux ρ v A_s in proportion to their overlap; outflow takes
/// the cell's axial momentum and total enthalpy with it, inflow brings the outside air's total
/// enthalpy and no axial momentum (the losses keep the total enthalpy).
class Airshaft {
 public:
  Airshaft(const AirshaftSpec& spec, const Atmosphere& atmosphere, double cellSize_m,
           std::size_t cellCount);

  /// Mean of a cell field (p or ρ) over the opening.
  double junctionMean(const std::vector<double>& cellValues) const;
  /// Wave arriving at the foot from the top at time t: g(t) = G(t − L_eff/c) [Pa].
  double incomingWave(const AirshaftWaveHistory& history, double t_s) const;
  /// Shaft velocity at the foot [m/s] for the junction static pressure p_j [Pa, absolute],
  /// density ρ_j and the arriving wave g [Pa].
  double velocity(double junctionPressure_pa, double junctionDensity, double incoming_pa) const;
  /// Wave sent up the shaft, f = ρ_a c v + g [Pa].
  double outgoingWave(double v_m_s, double incoming_pa) const;
  /// Wave sent down from the top at time t (from the recorded f arriving there) [Pa].
  double topWave(const AirshaftWaveHistory& history, double t_s) const;
  /// Gauge pressure in the shaft at time t, `depth_m` below the top opening: f(t − z/c) +
  /// g(t + z/c) at z = δ/2 + L − depth from the foot (half of the end corrections at each end).
  double gaugePressureAt(const AirshaftWaveHistory& history, double t_s, double depth_m) const;
  /// Records f and G at time t and drops what is older than one return time.
  void record(AirshaftWaveHistory& history, double t_s, double up_pa, double down_pa) const;
  /// Adds the shaft's mass, momentum and energy sources per unit length to the cells' rates.
  void addSources(double v_m_s, const std::vector<double>& rho, const std::vector<double>& u,
                  const std::vector<double>& p, std::vector<double>& massRate,
                  std::vector<double>& momentumRate, std::vector<double>& energyRate) const;
  /// Mass flux out of the tunnel [kg/s] at shaft velocity v.
  double massFlow_kg_s(double v_m_s, double junctionDensity) const;

  /// 2 A_t L_eff / (A_s c): decay time of a pressure step under a loss-free shaft [s].
  double relaxationTime_s(double tunnelArea_m2) const;
  double returnTime_s() const { return 2.0 * transitTime_; }  ///< T = 2 L_eff / c
  double effectiveLength_m() const { return effectiveLength_; }
  double frictionLoss() const { return frictionLoss_; }  ///< λ_s L / D_s

 private:
  AirshaftSpec spec_;
  double rhoAtm_;
  double pAtm_;
  double h0Atm_;  // total enthalpy of the outside air at rest [J/kg]
  double gamma_;
  double soundSpeed_;
  double effectiveLength_;
  double transitTime_;  // L_eff / c
  double frictionLoss_;
  double cellSize_;
  std::size_t firstCell_ = 0;
  std::vector<double> weights_;  // overlap of the opening with cells firstCell_..., sum 1
};

}  // namespace railcosim::fluid::core
