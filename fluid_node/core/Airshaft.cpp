#include "fluid_node/core/Airshaft.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fluid_node/core/WallFriction.hpp"

namespace railcosim::fluid::core {

Airshaft::Airshaft(const AirshaftSpec& spec, const Atmosphere& atmosphere, double cellSize_m,
                   std::size_t cellCount)
    : spec_(spec),
      rhoAtm_(atmosphere.density()),
      pAtm_(atmosphere.pressure_pa),
      gamma_(atmosphere.gamma),
      soundSpeed_(atmosphere.soundSpeed()),
      cellSize_(cellSize_m) {
  if (!(spec.area_m2 > 0.0 && spec.perimeter_m > 0.0 && spec.length_m > 0.0)) {
    throw std::invalid_argument("Airshaft: area, perimeter and length must be positive");
  }
  h0Atm_ = gamma_ / (gamma_ - 1.0) * pAtm_ / rhoAtm_;
  constexpr double kPi = 3.14159265358979323846;
  const double radius = std::sqrt(spec.area_m2 / kPi);
  effectiveLength_ = spec.length_m + spec.end_correction_factor * radius;
  transitTime_ = effectiveLength_ / soundSpeed_;
  const double dh = 4.0 * spec.area_m2 / spec.perimeter_m;
  frictionLoss_ = spec.roughness_m > 0.0
                      ? fullyRoughDarcyFactor(spec.roughness_m, dh) * spec.length_m / dh
                      : 0.0;
  // Opening [x − r_eq, x + r_eq] with the equivalent diameter of the section, clipped to the
  // tunnel; at least part of one cell.
  const double length = cellSize_m * static_cast<double>(cellCount);
  const double lo = std::clamp(spec.x_m - radius, 0.0, length);
  const double hi = std::clamp(spec.x_m + radius, 0.0, length);
  if (!(hi > lo)) throw std::invalid_argument("Airshaft: opening outside the tunnel");
  firstCell_ = std::min(cellCount - 1, static_cast<std::size_t>(std::floor(lo / cellSize_m)));
  const auto last = std::min(cellCount - 1, static_cast<std::size_t>(std::floor(hi / cellSize_m)));
  for (std::size_t i = firstCell_; i <= last; ++i) {
    const double a = std::max(lo, static_cast<double>(i) * cellSize_m);
    const double b = std::min(hi, static_cast<double>(i + 1) * cellSize_m);
    weights_.push_back(std::max(0.0, b - a) / (hi - lo));
  }
}

double Airshaft::junctionMean(const std::vector<double>& cellValues) const {
  double m = 0.0;
  for (std::size_t k = 0; k < weights_.size(); ++k) m += weights_[k] * cellValues[firstCell_ + k];
  return m;
}

namespace {

/// A recorded series at time t (linear between samples; 0 before the first one: still air).
double recorded(const std::vector<double>& tt, const std::vector<double>& v, double t) {
  if (tt.empty() || t <= tt.front()) return 0.0;
  if (t >= tt.back()) return v.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(tt.begin(), tt.end(), t) - tt.begin());
  const std::size_t lo = hi - 1;
  const double w = (t - tt[lo]) / (tt[hi] - tt[lo]);
  return (1.0 - w) * v[lo] + w * v[hi];
}

/// Root v ≥ 0 of a v² + b v = r for r ≥ 0 (a ≥ 0, b > 0), without cancellation.
double lossRoot(double a, double b, double r) {
  return 2.0 * r / (b + std::sqrt(b * b + 4.0 * a * r));
}

}  // namespace

double Airshaft::incomingWave(const AirshaftWaveHistory& h, double t) const {
  return recorded(h.time_s, h.down_pa, t - transitTime_);
}

double Airshaft::velocity(double pJ, double rhoJ, double g) const {
  const double r = (pJ - pAtm_) - 2.0 * g;
  const double b = rhoAtm_ * soundSpeed_;
  if (r < 0.0) return r / b;  // inflow leaves the foot as a jet: no loss here
  return lossRoot(0.5 * (spec_.loss_out + frictionLoss_) * rhoJ, b, r);
}

double Airshaft::outgoingWave(double v, double g) const {
  return rhoAtm_ * soundSpeed_ * v + g;
}

double Airshaft::topWave(const AirshaftWaveHistory& h, double t) const {
  const double f = recorded(h.time_s, h.up_pa, t - transitTime_);
  const double b = rhoAtm_ * soundSpeed_;
  // Outflow leaves the top as a jet (F + G = 0); inflow enters with its loss.
  const double v = f >= 0.0
                       ? 2.0 * f / b
                       : -lossRoot(0.5 * (spec_.loss_in + frictionLoss_) * rhoAtm_, b, -2.0 * f);
  return f - b * v;
}

double Airshaft::gaugePressureAt(const AirshaftWaveHistory& h, double t, double depth) const {
  const double z = 0.5 * (effectiveLength_ - spec_.length_m) + spec_.length_m - depth;
  return recorded(h.time_s, h.up_pa, t - z / soundSpeed_) +
         recorded(h.time_s, h.down_pa, t - (effectiveLength_ - z) / soundSpeed_);
}

void Airshaft::record(AirshaftWaveHistory& h, double t, double up, double down) const {
  h.time_s.push_back(t);
  h.up_pa.push_back(up);
  h.down_pa.push_back(down);
  // Keep one sample at or before t − T (for the interpolation) and everything after it.
  const double tOld = t - 2.0 * transitTime_;
  std::size_t drop = 0;
  while (drop + 1 < h.time_s.size() && h.time_s[drop + 1] <= tOld) ++drop;
  if (drop > 64) {
    const auto n = static_cast<std::ptrdiff_t>(drop);
    h.time_s.erase(h.time_s.begin(), h.time_s.begin() + n);
    h.up_pa.erase(h.up_pa.begin(), h.up_pa.begin() + n);
    h.down_pa.erase(h.down_pa.begin(), h.down_pa.begin() + n);
  }
}

double Airshaft::massFlow_kg_s(double v, double rhoJ) const {
  return (v >= 0.0 ? rhoJ : rhoAtm_) * v * spec_.area_m2;
}

void Airshaft::addSources(double v, const std::vector<double>& rho, const std::vector<double>& u,
                          const std::vector<double>& p, std::vector<double>& massRate,
                          std::vector<double>& momentumRate,
                          std::vector<double>& energyRate) const {
  if (v == 0.0) return;
  const double invDx = 1.0 / cellSize_;
  for (std::size_t k = 0; k < weights_.size(); ++k) {
    const std::size_t i = firstCell_ + k;
    if (v > 0.0) {
      // Outflow through the cell's share of the opening: its own air leaves.
      const double mdot = rho[i] * v * spec_.area_m2 * weights_[k] * invDx;
      const double h0 = gamma_ / (gamma_ - 1.0) * p[i] / rho[i] + 0.5 * u[i] * u[i];
      massRate[i] -= mdot;
      momentumRate[i] -= mdot * u[i];
      energyRate[i] -= mdot * h0;
    } else {
      const double mdot = rhoAtm_ * (-v) * spec_.area_m2 * weights_[k] * invDx;
      massRate[i] += mdot;
      energyRate[i] += mdot * h0Atm_;
    }
  }
}

double Airshaft::relaxationTime_s(double tunnelArea_m2) const {
  return 2.0 * tunnelArea_m2 * effectiveLength_ / (spec_.area_m2 * soundSpeed_);
}

}  // namespace railcosim::fluid::core
