#include "fluid_node/core/TunnelFlowSolver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fluid_node/core/SlopeLimiter.hpp"

namespace railcosim::fluid::core {
namespace {

/// Two-point Gauss mean of f over [a, b].
template <class F>
double gaussMean(double a, double b, F f) {
  const double mid = 0.5 * (a + b);
  const double half = 0.5 * (b - a) / std::sqrt(3.0);
  return 0.5 * (f(mid - half) + f(mid + half));
}

}  // namespace

TunnelFlowSolver::TunnelFlowSolver(const FlowSolverSettings& settings, double start_time_s)
    : settings_(settings),
      portal_(settings.portal, settings.atmosphere, settings.duct_area_m2),
      n_(static_cast<std::size_t>(
          std::max(4.0, std::round(settings.length_m / settings.cell_size_m)))),
      dx_(settings.length_m / static_cast<double>(n_)),
      length_(settings.length_m),
      gamma_(settings.atmosphere.gamma),
      pAtm_(settings.atmosphere.pressure_pa),
      trainSpeed_(settings.train ? settings.train->speed_m_s : 0.0),
      trainX0_(settings.train ? settings.train->nose_start_x_m : 0.0),
      trainLength_(settings.train ? settings.train->length_m() : 0.0) {
  if ((settings.left == BoundaryKind::Periodic) != (settings.right == BoundaryKind::Periodic)) {
    throw std::invalid_argument("TunnelFlowSolver: periodic must be set at both ends");
  }
  if (settings.train) {
    geometry_.emplace(*settings.train);
    if (settings.portal_entry == PortalEntryModel::Howe) {
      entry_.emplace(*settings.train, settings.duct_area_m2, settings.length_m);
    }
    if (settings.left == BoundaryKind::Periodic) {
      throw std::invalid_argument("TunnelFlowSolver: a train needs a non-periodic duct");
    }
  }
  faceArea_.assign(n_ + 1, settings.duct_area_m2);
  cellArea_.assign(n_, settings.duct_area_m2);
  cellAreaRate_.assign(n_, 0.0);
  trainPerimeter_.assign(n_, 0.0);
  noseWeight_.assign(n_, 0.0);
  tailWeight_.assign(n_, 0.0);
  rho_.assign(n_, 0.0);
  u_ = p_ = dRho_ = dU_ = dP_ = rho_;
  flux_.assign(n_ + 1, Flux{});
  for (const AirshaftSpec& a : settings.airshafts) {
    shafts_.emplace_back(a, settings.atmosphere, dx_, n_);
  }
  state_.shaft_velocity_m_s.assign(shafts_.size(), 0.0);
  state_.shaft_waves.assign(shafts_.size(), AirshaftWaveHistory{});
  for (Conserved* c : {&q0_, &q1_, &rhs_}) {
    c->m.assign(n_, 0.0);
    c->p.assign(n_, 0.0);
    c->e.assign(n_, 0.0);
  }
  state_.time_s = start_time_s;
  const Atmosphere& atm = settings.atmosphere;
  if (settings.unsteady_friction == UnsteadyFrictionModel::VardyBrown) {
    const double d = 4.0 * settings.duct_area_m2 / settings.duct_perimeter_m;
    unsteady_.emplace(d, atm.dynamicViscosity() / atm.density(),
                      settings.unsteady_friction_reynolds);
    state_.wall_memory.assign(n_ * unsteady_->termCount(), 0.0);
    state_.wall_shear.assign(n_, 0.0);
    uStart_.assign(n_, 0.0);
  }
  setPrimitives(std::vector<Primitive>(n_, Primitive{atm.density(), 0.0, atm.pressure_pa}));
}

double TunnelFlowSolver::noseX_m(double t) const {
  return trainX0_ + trainSpeed_ * t;
}
double TunnelFlowSolver::noseX_m() const {
  return noseX_m(state_.time_s);
}

double TunnelFlowSolver::cellAreaAt(std::size_t i, double noseX) const {
  if (!geometry_) return settings_.duct_area_m2;
  const double xl = static_cast<double>(i) * dx_;
  const double xr = xl + dx_;
  const double reach = trainReach_m(noseX);
  if (noseX + reach <= xl || noseX - trainLength_ - reach >= xr) return settings_.duct_area_m2;
  return settings_.duct_area_m2 - trainVolumeInCell(i, noseX) / dx_;
}

double TunnelFlowSolver::trainVolumeInCell(std::size_t i, double noseX) const {
  const double sl = noseX - static_cast<double>(i) * dx_;
  const double sr = sl - dx_;
  if (!smeared(noseX)) return geometry_->cumulativeVolume(sl) - geometry_->cumulativeVolume(sr);
  const PortalEntryGeometry::Blend b = entry_->blend(noseX, trainSpeed_);
  return entry_->cumulativeVolume(sl, b) - entry_->cumulativeVolume(sr, b);
}

bool TunnelFlowSolver::smeared(double noseX) const {
  if (!entry_) return false;
  const PortalEntryGeometry::Blend b = entry_->blend(noseX, trainSpeed_);
  return b.nose > 0.0 || b.tail > 0.0;
}

double TunnelFlowSolver::trainReach_m(double noseX) const {
  return smeared(noseX) ? entry_->support_m() : 0.0;
}

Primitive TunnelFlowSolver::toPrimitive(double m, double mom, double e, double area) const {
  const double rho = m / area;
  const double u = mom / m;
  const double p = (gamma_ - 1.0) * (e / area - 0.5 * rho * u * u);
  return {rho, u, p};
}

void TunnelFlowSolver::setPrimitives(const std::vector<Primitive>& cells) {
  if (cells.size() != n_) throw std::invalid_argument("setPrimitives: wrong number of cells");
  state_.mass.resize(n_);
  state_.momentum.resize(n_);
  state_.energy.resize(n_);
  const double x = noseX_m();
  for (std::size_t i = 0; i < n_; ++i) {
    const double a = cellAreaAt(i, x);
    const Primitive& w = cells[i];
    state_.mass[i] = a * w.rho;
    state_.momentum[i] = a * w.rho * w.u;
    state_.energy[i] = a * (w.p / (gamma_ - 1.0) + 0.5 * w.rho * w.u * w.u);
  }
}

void TunnelFlowSolver::setState(const State& s) {
  if (s.mass.size() != n_ || s.momentum.size() != n_ || s.energy.size() != n_ ||
      s.wall_memory.size() != state_.wall_memory.size() ||
      s.wall_shear.size() != state_.wall_shear.size() ||
      s.shaft_velocity_m_s.size() != shafts_.size() || s.shaft_waves.size() != shafts_.size()) {
    throw std::invalid_argument("TunnelFlowSolver::setState: wrong number of cells");
  }
  state_ = s;
}

void TunnelFlowSolver::updateGeometry(double t) {
  const double duct = settings_.duct_area_m2;
  // Reset the cells the train covered at the previous evaluation.
  for (std::size_t i = trainLo_; i < trainHi_; ++i) {
    cellArea_[i] = duct;
    cellAreaRate_[i] = 0.0;
    trainPerimeter_[i] = 0.0;
    noseWeight_[i] = 0.0;
    tailWeight_[i] = 0.0;
    faceArea_[i] = duct;
    faceArea_[i + 1] = duct;
  }
  trainLo_ = trainHi_ = 0;
  if (!geometry_) return;
  const double xn = noseX_m(t);
  const double xt = xn - trainLength_;
  const double reach = trainReach_m(xn);
  if (xn + reach <= 0.0 || xt - reach >= length_) return;
  const auto lo = static_cast<std::size_t>(std::max(0.0, std::floor((xt - reach) / dx_)));
  const auto hi =
      std::min(n_, static_cast<std::size_t>(std::max(0.0, std::ceil((xn + reach) / dx_))));
  trainLo_ = lo;
  trainHi_ = hi;
  const TrainGeometry& g = *geometry_;
  if (smeared(xn)) {
    // Howe's portal entry: the law with the nose and tail regions smeared near a portal
    // (PortalEntryGeometry); the cell area's rate includes the reshaping through the blend.
    const PortalEntryGeometry& e = *entry_;
    const PortalEntryGeometry::Blend b = e.blend(xn, trainSpeed_);
    for (std::size_t f = lo; f <= hi; ++f)
      faceArea_[f] = duct - e.area(xn - static_cast<double>(f) * dx_, b);
    for (std::size_t i = lo; i < hi; ++i) {
      const double sl = xn - static_cast<double>(i) * dx_;
      const double sr = sl - dx_;
      cellArea_[i] = duct - (e.cumulativeVolume(sl, b) - e.cumulativeVolume(sr, b)) / dx_;
      cellAreaRate_[i] = -(trainSpeed_ * (e.area(sl, b) - e.area(sr, b)) + e.reshapeRate(sl, b) -
                           e.reshapeRate(sr, b)) /
                         dx_;
      trainPerimeter_[i] = gaussMean(sr, sl, [&e, &b](double s) { return e.perimeter(s, b); });
      noseWeight_[i] = e.noseFraction(sl, b) - e.noseFraction(sr, b);
      tailWeight_[i] = e.tailFraction(sl, b) - e.tailFraction(sr, b);
    }
    return;
  }
  for (std::size_t f = lo; f <= hi; ++f)
    faceArea_[f] = duct - g.area(xn - static_cast<double>(f) * dx_);
  for (std::size_t i = lo; i < hi; ++i) {
    const double xl = static_cast<double>(i) * dx_;
    const double sl = xn - xl;  // s at the left face (further behind the nose)
    const double sr = sl - dx_;
    cellArea_[i] = duct - (g.cumulativeVolume(sl) - g.cumulativeVolume(sr)) / dx_;
    // dĀ/dt = −(1/Δx) d/dt ∫ a dx = −(U/Δx) (a(s_l) − a(s_r)).
    cellAreaRate_[i] = -trainSpeed_ * (g.area(sl) - g.area(sr)) / dx_;
    trainPerimeter_[i] = gaussMean(sr, sl, [&g](double s) { return g.perimeter(s); });
    noseWeight_[i] = g.noseFraction(sl) - g.noseFraction(sr);
    tailWeight_[i] = g.tailFraction(sl) - g.tailFraction(sr);
  }
}

void TunnelFlowSolver::computePrimitives(const std::vector<double>& m,
                                         const std::vector<double>& mom,
                                         const std::vector<double>& e, double t) {
  for (std::size_t i = 0; i < n_; ++i) {
    const Primitive w = toPrimitive(m[i], mom[i], e[i], cellArea_[i]);
    if (!(w.rho > 0.0 && w.p > 0.0)) {
      std::ostringstream os;
      os << "tunnel flow became non-physical at x = " << cellCentre_m(i) << " m, t = " << t
         << " s (rho = " << w.rho << ", p = " << w.p << "); reduce fluid.cfl or cell_size_m";
      throw std::runtime_error(os.str());
    }
    rho_[i] = w.rho;
    u_[i] = w.u;
    p_[i] = w.p;
  }
}

double TunnelFlowSolver::maxSignalSpeed() const {
  double s = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    s = std::max(s, std::fabs(u_[i]) + std::sqrt(gamma_ * p_[i] / rho_[i]));
  }
  return s;
}

Primitive TunnelFlowSolver::reconstructedLeftOfFace(std::size_t f) const {
  const std::size_t i = f - 1;  // cell left of face f
  Primitive w{rho_[i] + 0.5 * dRho_[i], u_[i] + 0.5 * dU_[i], p_[i] + 0.5 * dP_[i]};
  if (!(w.rho > 0.0 && w.p > 0.0)) w = {rho_[i], u_[i], p_[i]};
  return w;
}

Primitive TunnelFlowSolver::reconstructedRightOfFace(std::size_t f) const {
  const std::size_t i = f;  // cell right of face f
  Primitive w{rho_[i] - 0.5 * dRho_[i], u_[i] - 0.5 * dU_[i], p_[i] - 0.5 * dP_[i]};
  if (!(w.rho > 0.0 && w.p > 0.0)) w = {rho_[i], u_[i], p_[i]};
  return w;
}

void TunnelFlowSolver::trainForcesPerLength(std::size_t i, const Primitive& w, double* fTrain,
                                            double* fWall) const {
  // Tunnel wall, at rest: τ = (λ/8) ρ u|u| on the duct perimeter.
  *fWall =
      -0.125 * settings_.darcy_friction * w.rho * w.u * std::fabs(w.u) * settings_.duct_perimeter_m;
  if (unsteady_) *fWall -= state_.wall_shear[i] * settings_.duct_perimeter_m;
  *fTrain = 0.0;
  if (!geometry_ || trainPerimeter_[i] == 0.0) return;
  const TrainSpec& tr = *settings_.train;
  const double rel = w.u - trainSpeed_;  // air relative to the train
  const double q = 0.5 * w.rho * rel * std::fabs(rel);
  const double friction = -tr.skin_friction_coefficient * q * trainPerimeter_[i];
  // Nose/tail loss: a total-pressure loss ξ ½ρw|w| of the flow passing the nose (tail), w the air
  // velocity relative to the train, spread along the nose (tail) like its area change; the train
  // takes the reaction ξ ½ρw|w|·A_flow.
  const double losses =
      -(tr.nose_loss_coefficient * noseWeight_[i] + tr.tail_loss_coefficient * tailWeight_[i]) * q *
      cellArea_[i] / dx_;
  *fTrain = friction + losses;
}

void TunnelFlowSolver::computeSlopes() {
  const Limiter lim = settings_.numerics.limiter;
  auto ghost = [&](BoundaryKind kind, std::size_t inner, std::size_t wrap) {
    Primitive g{rho_[inner], u_[inner], p_[inner]};
    if (kind == BoundaryKind::Wall) g.u = -g.u;
    if (kind == BoundaryKind::Periodic) g = {rho_[wrap], u_[wrap], p_[wrap]};
    return g;
  };
  const Primitive gl = ghost(settings_.left, 0, n_ - 1);
  const Primitive gr = ghost(settings_.right, n_ - 1, 0);
  for (std::size_t i = 0; i < n_; ++i) {
    const bool first = i == 0;
    const bool last = i + 1 == n_;
    if ((first && settings_.left == BoundaryKind::Portal) ||
        (last && settings_.right == BoundaryKind::Portal)) {
      dRho_[i] = dU_[i] = dP_[i] = 0.0;  // first order next to an open end
      continue;
    }
    const double rm = first ? gl.rho : rho_[i - 1];
    const double um = first ? gl.u : u_[i - 1];
    const double pm = first ? gl.p : p_[i - 1];
    const double rp = last ? gr.rho : rho_[i + 1];
    const double up = last ? gr.u : u_[i + 1];
    const double pp = last ? gr.p : p_[i + 1];
    dRho_[i] = limitedSlope(lim, rho_[i] - rm, rp - rho_[i]);
    dU_[i] = limitedSlope(lim, u_[i] - um, up - u_[i]);
    dP_[i] = limitedSlope(lim, p_[i] - pm, pp - p_[i]);
  }
}

void TunnelFlowSolver::leftEndFlux(double phiL) {
  const Primitive in = reconstructedRightOfFace(0);
  switch (settings_.left) {
    case BoundaryKind::Wall:
      flux_[0] = {0.0, wallPressure({in.rho, -in.u, in.p}, gamma_), 0.0};
      break;
    case BoundaryKind::Transmissive:
      flux_[0] = physicalFlux(in, gamma_);
      break;
    case BoundaryKind::Portal:
    case BoundaryKind::Periodic: {
      // Outward = −x: the train (moving +x) enters through the left portal plane.
      const double s = faceArea_[0] / settings_.duct_area_m2;
      const double qTrain = -(1.0 - s) * trainSpeed_;
      Primitive face = portal_.faceState({in.rho, -in.u, in.p}, phiL, s, qTrain);
      faceOutLeft_ = s * face.u + qTrain;
      face.u = -face.u;
      flux_[0] = physicalFlux(face, gamma_);
      break;
    }
  }
}

void TunnelFlowSolver::rightEndFlux(double phiR) {
  const Primitive inR = reconstructedLeftOfFace(n_);
  switch (settings_.right) {
    case BoundaryKind::Wall:
      flux_[n_] = {0.0, wallPressure(inR, gamma_), 0.0};
      break;
    case BoundaryKind::Transmissive:
      flux_[n_] = physicalFlux(inR, gamma_);
      break;
    case BoundaryKind::Portal:
    case BoundaryKind::Periodic: {
      const double s = faceArea_[n_] / settings_.duct_area_m2;
      const double qTrain = (1.0 - s) * trainSpeed_;
      const Primitive face = portal_.faceState(inR, phiR, s, qTrain);
      faceOutRight_ = s * face.u + qTrain;
      flux_[n_] = physicalFlux(face, gamma_);
      break;
    }
  }
}

void TunnelFlowSolver::cellResiduals(Conserved& rhs) const {
  const double invDx = 1.0 / dx_;
  for (std::size_t i = 0; i < n_; ++i) {
    const double al = faceArea_[i];
    const double ar = faceArea_[i + 1];
    const Flux& fl = flux_[i];
    const Flux& fr = flux_[i + 1];
    const Primitive w{rho_[i], u_[i], p_[i]};
    double fTrain = 0.0;
    double fWall = 0.0;
    trainForcesPerLength(i, w, &fTrain, &fWall);
    rhs.m[i] = -(ar * fr.mass - al * fl.mass) * invDx;
    // Pressure flux and area source p_i (A_r − A_l) combined: exact balance at rest.
    rhs.p[i] = -((fr.momentum - w.p) * ar - (fl.momentum - w.p) * al) * invDx + fTrain + fWall;
    rhs.e[i] =
        -(ar * fr.energy - al * fl.energy) * invDx - w.p * cellAreaRate_[i] + fTrain * trainSpeed_;
  }
}

void TunnelFlowSolver::assembleRhs(const Conserved& q, double t, Conserved& rhs) {
  const double phiL = q.phiL;
  const double phiR = q.phiR;
  const bool periodic = settings_.left == BoundaryKind::Periodic;
  computeSlopes();
  for (std::size_t f = 1; f < n_; ++f) {
    flux_[f] = hllcFlux(reconstructedLeftOfFace(f), reconstructedRightOfFace(f), gamma_);
  }
  faceOutLeft_ = faceOutRight_ = 0.0;
  if (periodic) {
    const Primitive l{rho_[n_ - 1] + 0.5 * dRho_[n_ - 1], u_[n_ - 1] + 0.5 * dU_[n_ - 1],
                      p_[n_ - 1] + 0.5 * dP_[n_ - 1]};
    flux_[0] = flux_[n_] = hllcFlux(l, reconstructedRightOfFace(0), gamma_);
  } else {
    leftEndFlux(phiL);  // outward = −x
    rightEndFlux(phiR);
  }
  cellResiduals(rhs);
  for (std::size_t k = 0; k < shafts_.size(); ++k) {
    const Airshaft& a = shafts_[k];
    const double v = a.velocity(a.junctionMean(p_), a.junctionMean(rho_),
                                a.incomingWave(state_.shaft_waves[k], t));
    a.addSources(v, rho_, u_, p_, rhs.m, rhs.p, rhs.e);
  }
  rhs.phiL = settings_.left == BoundaryKind::Portal ? portal_.phiRate(faceOutLeft_, phiL) : 0.0;
  rhs.phiR = settings_.right == BoundaryKind::Portal ? portal_.phiRate(faceOutRight_, phiR) : 0.0;
}

void TunnelFlowSolver::substep(double h) {
  const double t = state_.time_s;
  State& s = state_;
  q0_.m = s.mass;
  q0_.p = s.momentum;
  q0_.e = s.energy;
  q0_.phiL = s.phi_left_m_s;
  q0_.phiR = s.phi_right_m_s;
  // Stage 1 (geometry and primitives at t already computed by advanceTo).
  assembleRhs(q0_, t, rhs_);
  for (std::size_t i = 0; i < n_; ++i) {
    q1_.m[i] = q0_.m[i] + h * rhs_.m[i];
    q1_.p[i] = q0_.p[i] + h * rhs_.p[i];
    q1_.e[i] = q0_.e[i] + h * rhs_.e[i];
  }
  q1_.phiL = q0_.phiL + h * rhs_.phiL;
  q1_.phiR = q0_.phiR + h * rhs_.phiR;
  updateGeometry(t + h);
  computePrimitives(q1_.m, q1_.p, q1_.e, t + h);
  assembleRhs(q1_, t + h, rhs_);
  if (settings_.numerics.integrator == TimeIntegrator::SspRk2) {
    // Heun / SSP-RK(2,2) (Shu & Osher 1988), increment form: a state at rest stays bit-exact.
    for (std::size_t i = 0; i < n_; ++i) {
      s.mass[i] = q0_.m[i] + 0.5 * (q1_.m[i] - q0_.m[i] + h * rhs_.m[i]);
      s.momentum[i] = q0_.p[i] + 0.5 * (q1_.p[i] - q0_.p[i] + h * rhs_.p[i]);
      s.energy[i] = q0_.e[i] + 0.5 * (q1_.e[i] - q0_.e[i] + h * rhs_.e[i]);
    }
    s.phi_left_m_s = q0_.phiL + 0.5 * (q1_.phiL - q0_.phiL + h * rhs_.phiL);
    s.phi_right_m_s = q0_.phiR + 0.5 * (q1_.phiR - q0_.phiR + h * rhs_.phiR);
    return;
  }
  // SSP-RK(3,3) (Shu & Osher 1988), increment form.
  for (std::size_t i = 0; i < n_; ++i) {
    q1_.m[i] = q0_.m[i] + 0.25 * (q1_.m[i] - q0_.m[i] + h * rhs_.m[i]);
    q1_.p[i] = q0_.p[i] + 0.25 * (q1_.p[i] - q0_.p[i] + h * rhs_.p[i]);
    q1_.e[i] = q0_.e[i] + 0.25 * (q1_.e[i] - q0_.e[i] + h * rhs_.e[i]);
  }
  q1_.phiL = q0_.phiL + 0.25 * (q1_.phiL - q0_.phiL + h * rhs_.phiL);
  q1_.phiR = q0_.phiR + 0.25 * (q1_.phiR - q0_.phiR + h * rhs_.phiR);
  updateGeometry(t + 0.5 * h);
  computePrimitives(q1_.m, q1_.p, q1_.e, t + 0.5 * h);
  assembleRhs(q1_, t + 0.5 * h, rhs_);
  constexpr double kTwoThirds = 2.0 / 3.0;
  for (std::size_t i = 0; i < n_; ++i) {
    s.mass[i] = q0_.m[i] + kTwoThirds * (q1_.m[i] - q0_.m[i] + h * rhs_.m[i]);
    s.momentum[i] = q0_.p[i] + kTwoThirds * (q1_.p[i] - q0_.p[i] + h * rhs_.p[i]);
    s.energy[i] = q0_.e[i] + kTwoThirds * (q1_.e[i] - q0_.e[i] + h * rhs_.e[i]);
  }
  s.phi_left_m_s = q0_.phiL + kTwoThirds * (q1_.phiL - q0_.phiL + h * rhs_.phiL);
  s.phi_right_m_s = q0_.phiR + kTwoThirds * (q1_.phiR - q0_.phiR + h * rhs_.phiR);
}

void TunnelFlowSolver::advanceTo(double t_end) {
  if (t_end < state_.time_s) throw std::invalid_argument("advanceTo: end time before state time");
  const double tau = portal_.timeConstant_s();
  const bool portals =
      settings_.left == BoundaryKind::Portal || settings_.right == BoundaryKind::Portal;
  while (t_end - state_.time_s > 1e-12 * std::max(1.0, std::fabs(t_end))) {
    const double t = state_.time_s;
    updateGeometry(t);
    computePrimitives(state_.mass, state_.momentum, state_.energy, t);
    double hMax = settings_.numerics.cfl * dx_ / maxSignalSpeed();
    if (portals && tau > 0.0) hMax = std::min(hMax, tau);  // explicit radiation ODE stays stable
    // A shaft's returning wave must come from recorded sub-steps.
    for (const Airshaft& a : shafts_) hMax = std::min(hMax, 0.25 * a.returnTime_s());
    const double remaining = t_end - t;
    const double count = std::ceil(remaining / hMax);
    const double h = remaining / count;
    if (unsteady_) beginUnsteadyFriction();
    substep(h);
    state_.time_s = count <= 1.0 ? t_end : t + h;
    if (!shafts_.empty()) recordShaftWaves();
    if (unsteady_) endUnsteadyFriction(h);
    ++state_.substeps;
  }
  state_.time_s = t_end;
}

void TunnelFlowSolver::recordShaftWaves() {
  // Junction state at the end of the sub-step: shaft velocity and the wave it sends up.
  updateGeometry(state_.time_s);
  computePrimitives(state_.mass, state_.momentum, state_.energy, state_.time_s);
  for (std::size_t k = 0; k < shafts_.size(); ++k) {
    const Airshaft& a = shafts_[k];
    AirshaftWaveHistory& h = state_.shaft_waves[k];
    const double g = a.incomingWave(h, state_.time_s);
    const double v = a.velocity(a.junctionMean(p_), a.junctionMean(rho_), g);
    state_.shaft_velocity_m_s[k] = v;
    a.record(h, state_.time_s, a.outgoingWave(v, g), a.topWave(h, state_.time_s));
  }
}

void TunnelFlowSolver::beginUnsteadyFriction() {
  // Operator split: τ_u of the memory at the start of the sub-step (state_.wall_shear) acts
  // through its stages.
  uStart_ = u_;
}

void TunnelFlowSolver::endUnsteadyFriction(double h) {
  // Memory update with the velocity change of the sub-step (exact for u linear in time), and
  // τ_u of the new memory for the next sub-step.
  unsteady_->prepare(h);
  for (std::size_t i = 0; i < n_; ++i)
    uStart_[i] = state_.momentum[i] / state_.mass[i] - uStart_[i];
  unsteady_->updateCells(state_.wall_memory.data(), uStart_.data(), state_.wall_shear.data(), n_,
                         settings_.atmosphere.dynamicViscosity());
}

Primitive TunnelFlowSolver::primitive(std::size_t i) const {
  return toPrimitive(state_.mass[i], state_.momentum[i], state_.energy[i],
                     cellAreaAt(i, noseX_m()));
}

double TunnelFlowSolver::cellArea_m2(std::size_t i) const {
  return cellAreaAt(i, noseX_m());
}

double TunnelFlowSolver::gaugePressureAt(double x) const {
  if (x < 0.0 || x > length_) return 0.0;
  const double r = x / dx_ - 0.5;
  if (r <= 0.0) return primitive(0).p - pAtm_;
  if (r >= static_cast<double>(n_ - 1)) return primitive(n_ - 1).p - pAtm_;
  const auto i = static_cast<std::size_t>(r);
  const double w = r - static_cast<double>(i);
  return (1.0 - w) * primitive(i).p + w * primitive(i + 1).p - pAtm_;
}

double TunnelFlowSolver::velocityAt(double x) const {
  if (x < 0.0 || x > length_) return 0.0;
  const double r = x / dx_ - 0.5;
  if (r <= 0.0) return primitive(0).u;
  if (r >= static_cast<double>(n_ - 1)) return primitive(n_ - 1).u;
  const auto i = static_cast<std::size_t>(r);
  const double w = r - static_cast<double>(i);
  return (1.0 - w) * primitive(i).u + w * primitive(i + 1).u;
}

CarFlowSample TunnelFlowSolver::sampleCar(double sFront, double sRear) const {
  CarFlowSample out;
  if (!geometry_) return out;
  const TrainGeometry& g = *geometry_;
  const TrainSpec& tr = *settings_.train;
  const double xn = noseX_m();
  const double xFront = xn - sFront;
  const double xRear = xn - sRear;
  const double lo = std::max(0.0, xRear);
  const double hi = std::min(length_, xFront);
  if (hi <= lo) return out;
  out.inside_fraction = (hi - lo) / (xFront - xRear);
  const auto iLo = static_cast<std::size_t>(std::floor(lo / dx_));
  const auto iHi = std::min(n_, static_cast<std::size_t>(std::ceil(hi / dx_)));
  double lenSum = 0.0;
  for (std::size_t i = iLo; i < iHi; ++i) {
    const double xa = std::max(lo, static_cast<double>(i) * dx_);
    const double xb = std::min(hi, static_cast<double>(i + 1) * dx_);
    if (xb <= xa) continue;
    const double area = cellAreaAt(i, xn);
    const Primitive w = toPrimitive(state_.mass[i], state_.momentum[i], state_.energy[i], area);
    const double len = xb - xa;
    const double sa = xn - xa;  // larger s
    const double sb = xn - xb;
    // ∫ p da/dx dx with a(x) = a_train(x_nose − x) and p linear in the cell (central slope):
    // p_i Δa + p'·∫(x − x_i) da, ∫(x − x_i) da = [(x − x_i) a] − ∫a dx (exact area integrals).
    const double aA = g.area(sa);
    const double aB = g.area(sb);
    const double xc = cellCentre_m(i);
    const double vol = g.cumulativeVolume(sa) - g.cumulativeVolume(sb);
    const double moment = (xb - xc) * aB - (xa - xc) * aA - vol;
    out.pressure_force_x_n += (w.p - pAtm_) * (aB - aA) + pressureSlope(i, xn) * moment;
    const double rel = w.u - trainSpeed_;
    const double q = 0.5 * w.rho * rel * std::fabs(rel);
    const double perimeterLen = len * gaussMean(sb, sa, [&g](double s) { return g.perimeter(s); });
    const double lossWeight = tr.nose_loss_coefficient * (g.noseFraction(sa) - g.noseFraction(sb)) +
                              tr.tail_loss_coefficient * (g.tailFraction(sa) - g.tailFraction(sb));
    out.friction_force_x_n +=
        tr.skin_friction_coefficient * q * perimeterLen + lossWeight * q * area;
    out.relative_speed_m_s += (trainSpeed_ - w.u) * len;
    out.density_kg_m3 += w.rho * len;
    lenSum += len;
  }
  out.relative_speed_m_s /= lenSum;
  out.density_kg_m3 /= lenSum;
  // End faces (windshield cuts): rear face pushed forward, front face pushed back.
  if (xRear >= 0.0 && xRear <= length_)
    out.pressure_force_x_n += gaugePressureAt(xRear) * g.area(sRear);
  if (xFront >= 0.0 && xFront <= length_)
    out.pressure_force_x_n -= gaugePressureAt(xFront) * g.area(sFront);
  return out;
}

double TunnelFlowSolver::pressureSlope(std::size_t i, double noseX) const {
  if (n_ < 3) return 0.0;
  const std::size_t lo = i == 0 ? 0 : i - 1;
  const std::size_t hi = i + 1 == n_ ? i : i + 1;
  auto pressure = [&](std::size_t j) {
    return toPrimitive(state_.mass[j], state_.momentum[j], state_.energy[j], cellAreaAt(j, noseX))
        .p;
  };
  return (pressure(hi) - pressure(lo)) / (static_cast<double>(hi - lo) * dx_);
}

double TunnelFlowSolver::shaftMassFlow_kg_s(std::size_t k) const {
  const Airshaft& a = shafts_.at(k);
  std::vector<double> rho(n_);
  for (std::size_t i = 0; i < n_; ++i) rho[i] = primitive(i).rho;
  return a.massFlow_kg_s(state_.shaft_velocity_m_s[k], a.junctionMean(rho));
}

double TunnelFlowSolver::totalMass_kg() const {
  double m = 0.0;
  for (double v : state_.mass) m += v;
  return m * dx_;
}

double TunnelFlowSolver::totalEnergy_j() const {
  double e = 0.0;
  for (double v : state_.energy) e += v;
  return e * dx_;
}

}  // namespace railcosim::fluid::core
