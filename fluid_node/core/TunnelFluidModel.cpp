#include "fluid_node/core/TunnelFluidModel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fluid_node/core/WallFriction.hpp"

namespace railcosim::fluid::core {
namespace {

FlowSolverSettings flowSettings(const FluidSpec& spec) {
  FlowSolverSettings s;
  s.length_m = spec.tunnel.length_m;
  s.cell_size_m = spec.numerics.cell_size_m;
  s.duct_area_m2 = spec.tunnel.area_m2;
  s.duct_perimeter_m = spec.tunnel.perimeter_m;
  s.darcy_friction =
      fullyRoughDarcyFactor(spec.tunnel.roughness_m, spec.tunnel.hydraulicDiameter_m());
  s.unsteady_friction = spec.wall_friction.unsteady;
  // Base-flow Re of the weighting: given, or the piston flow β·U·D_h/ν (≥ 1e4; its value hardly
  // matters: the weighting decays over D²/(4ν)·C* ≈ 10–50 s, longer than the waves' periods).
  const double d = spec.tunnel.hydraulicDiameter_m();
  const double beta = spec.train.area_m2 / spec.tunnel.area_m2;
  const double nu = spec.atmosphere.dynamicViscosity() / spec.atmosphere.density();
  s.unsteady_friction_reynolds = spec.wall_friction.reynolds_number > 0.0
                                     ? spec.wall_friction.reynolds_number
                                     : std::max(1e4, beta * spec.train.speed_m_s * d / nu);
  s.left = s.right = BoundaryKind::Portal;
  s.portal = spec.portal;
  s.portal_entry = spec.portal_entry;
  s.airshafts = spec.airshafts;
  s.atmosphere = spec.atmosphere;
  s.numerics = spec.numerics;
  s.train = spec.train;
  return s;
}

}  // namespace

TunnelFluidModel::TunnelFluidModel(const FluidSpec& spec)
    : spec_(spec), buffeting_(spec.loads.buffeting) {
  const std::size_t nCars = spec.train.cars.size();
  if (nCars == 0) throw std::invalid_argument("TunnelFluidModel: the train has no cars");
  if (spec.loads.cars.size() != nCars) {
    throw std::invalid_argument("TunnelFluidModel: one set of load coefficients per car needed");
  }
  if (spec.environment == EnvironmentKind::Tunnel1d) {
    flow_.emplace(flowSettings(spec), spec.start_time_s);
  }
  for (const auto& c : spec.loads.cars) carModels_.emplace_back(c, spec.train.area_m2);
  state_.cars.assign(nCars, CarState{AdmittanceLag(spec.loads.admittance_time_constant_s),
                                     AdmittanceLag(spec.loads.admittance_time_constant_s)});
  state_.time_s = spec.start_time_s;
  inputs_.assign(nCars, railcosim::core::BodyMotion{});
  evaluateLoads(0.0, 0);
  saveCheckpoint();
  refreshChannels();  // the initial state's channels (protocol: published before READY)
}

double TunnelFluidModel::noseX_m(double t) const {
  return spec_.train.nose_start_x_m + spec_.train.speed_m_s * t;
}

void TunnelFluidModel::setInputs(const railcosim::core::KinematicsSet& input) {
  if (input.size() != inputs_.size()) {
    std::ostringstream os;
    os << "fluid model: kinematics for " << input.size() << " bodies received, the case has "
       << inputs_.size() << " cars";
    throw std::invalid_argument(os.str());
  }
  if (!railcosim::core::allFinite(input))
    throw std::invalid_argument("fluid model: non-finite kinematics");
  inputs_ = input;
}

void TunnelFluidModel::saveCheckpoint() {
  checkpoint_ = state_;
  if (flow_) flowCheckpoint_ = flow_->state();  // copy-assigns into the kept storage
  hasFlowAtStepEnd_ = false;
}

void TunnelFluidModel::restoreCheckpoint() {
  state_ = checkpoint_;
  if (flow_ && flowCheckpoint_) flow_->setState(*flowCheckpoint_);
}

void TunnelFluidModel::advance(const railcosim::core::StepInfo& step) {
  if (std::fabs(step.t_s - state_.time_s) > 1e-9 * std::max(1.0, std::fabs(step.t_s))) {
    std::ostringstream os;
    os << "fluid model: step " << step.step << " starts at t = " << step.t_s
       << " s but the state is at t = " << state_.time_s << " s (restore the checkpoint first)";
    throw std::logic_error(os.str());
  }
  if (!(step.dt_s > 0.0)) throw std::invalid_argument("fluid model: dt_s must be positive");
  const double tEnd = step.endTime();
  lastDt_s_ = step.dt_s;
  lastStep_ = step.step;
  if (flow_) advanceFlowTo(tEnd);
  state_.time_s = tEnd;
  evaluateLoads(step.dt_s, step.step);
}

void TunnelFluidModel::advanceFlowTo(double tEnd) {
  // advance() starts from the checkpoint (a restored or a just saved one), so a kept end state
  // of the same end time is the flow this advance would compute.
  if (hasFlowAtStepEnd_ && flowAtStepEnd_.time_s == tEnd) {
    flow_->setState(flowAtStepEnd_);
    return;
  }
  // The look-ahead of the last step, if it started where this step starts and ends where it ends.
  if (hasFlowAhead_ && flowAhead_.time_s == tEnd && flowCheckpoint_ &&
      flowCheckpoint_->time_s == aheadFrom_s_) {
    std::swap(flowAtStepEnd_, flowAhead_);
    hasFlowAhead_ = false;
    hasFlowAtStepEnd_ = true;
    flow_->setState(flowAtStepEnd_);
    return;
  }
  flow_->advanceTo(tEnd);
  flowAtStepEnd_ = flow_->state();  // copy-assigns into the kept storage
  hasFlowAtStepEnd_ = true;
}

void TunnelFluidModel::afterAnswer() {
  if (!flow_ || !hasFlowAtStepEnd_ || !(lastDt_s_ > 0.0)) return;
  if (hasFlowAhead_ && aheadFrom_s_ == flowAtStepEnd_.time_s) return;  // a redo: done already
  // Only on the coupler's time grid (t = step·dt, end = t + dt; docs/protocol.md §4), where the
  // next step's end is known exactly; elsewhere a look-ahead could not be taken.
  using railcosim::core::StepInfo;
  if (flowAtStepEnd_.time_s != StepInfo::onGrid(lastStep_, lastDt_s_).endTime()) return;
  if (!lookahead_) lookahead_.emplace(*flow_);
  lookahead_->setState(flowAtStepEnd_);
  // The next step's end as the coupler computes it: the look-ahead is taken only when it ends
  // exactly there, and t_n + dt + dt differs from (n + 1)·dt + dt in the last bit for about a
  // third of the steps.
  lookahead_->advanceTo(StepInfo::onGrid(lastStep_ + 1, lastDt_s_).endTime());
  flowAhead_ = lookahead_->state();
  aheadFrom_s_ = flowAtStepEnd_.time_s;
  hasFlowAhead_ = true;
}

void TunnelFluidModel::evaluateLoads(double dt, std::uint64_t step) {
  const TrainSpec& tr = spec_.train;
  const double rhoAtm = spec_.atmosphere.density();
  const std::size_t n = tr.cars.size();
  state_.loads.resize(n);
  if (dt > 0.0) {
    state_.buffeting = buffeting_.advance(state_.buffeting, step, dt, tr.speed_m_s);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double sFront = tr.carFrontOffset_m(k);
    const double sRear = sFront + tr.cars[k].length_m;
    const CarFlowSample sample = flow_ ? flow_->sampleCar(sFront, sRear) : CarFlowSample{};
    CarLoadModel::Forces f = carModels_[k].quasiSteady(sample, tr.speed_m_s, rhoAtm, inputs_[k]);
    CarState& cs = state_.cars[k];
    double fy = 0.0;
    double fz = 0.0;
    if (dt > 0.0) {
      fy = cs.lagY.update(f.fy, dt);
      fz = cs.lagZ.update(f.fz, dt);
    } else {
      cs.lagY.reset(f.fy);
      cs.lagZ.reset(f.fz);
      fy = f.fy;
      fz = f.fz;
    }
    if (buffeting_.enabled() && k + 1 == n) {
      const double qa = f.dynamic_pressure_pa * tr.area_m2;
      fz += qa * buffeting_.liftCoefficient(state_.buffeting);
      fy += qa * buffeting_.sideCoefficient(state_.buffeting);
    }
    state_.loads[k] = carModels_[k].assemble(f.fx, fy, fz);
  }
}

double TunnelFluidModel::relativeAirSpeedAt(double x) const {
  const double u = flow_ ? flow_->velocityAt(x) : 0.0;
  return spec_.train.speed_m_s - u;
}

std::vector<double> TunnelFluidModel::probePressures_pa() const {
  std::vector<double> p;
  p.reserve(spec_.tunnel_probes.size() + spec_.train_probes.size());
  for (const auto& probe : spec_.tunnel_probes) {
    p.push_back(flow_ ? flow_->gaugePressureAt(probe.x_m) : 0.0);
  }
  const double nose = noseX_m();
  for (const auto& probe : spec_.train_probes) {
    const double x = nose - spec_.train.carFrontOffset_m(probe.car) - probe.x_m;
    const double inside = flow_ && x >= 0.0 && x <= spec_.tunnel.length_m;
    const double rho =
        inside
            ? flow_
                  ->primitive(std::min(flow_->cellCount() - 1, static_cast<std::size_t>(std::max(
                                                                   0.0, x / flow_->cellSize_m()))))
                  .rho
            : spec_.atmosphere.density();
    const double w = inside ? relativeAirSpeedAt(x) : spec_.train.speed_m_s;
    const double stat = flow_ ? flow_->gaugePressureAt(x) : 0.0;
    p.push_back(stat + probe.stagnation_cp * 0.5 * rho * w * w);
  }
  for (const auto& probe : spec_.shaft_probes) {
    p.push_back(flow_ ? flow_->shaftGaugePressureAt(probe.shaft, probe.depth_m) : 0.0);
  }
  return p;
}

std::vector<std::string> TunnelFluidModel::probeNames() const {
  std::vector<std::string> names;
  for (const auto& probe : spec_.tunnel_probes) names.push_back(probe.name);
  for (const auto& probe : spec_.train_probes) names.push_back(probe.name);
  for (const auto& probe : spec_.shaft_probes) names.push_back(probe.name);
  return names;
}

void TunnelFluidModel::acceptStep(const railcosim::core::StepInfo& step) {
  (void)step;
  refreshChannels();
}

void TunnelFluidModel::refreshChannels() {
  channels_ = probePressures_pa();
  for (const auto& load : state_.loads) {
    for (int i = 0; i < 3; ++i) channels_.push_back(load.force[i]);
    for (int i = 0; i < 3; ++i) channels_.push_back(load.moment[i]);
  }
}

std::vector<railcosim::core::ChannelInfo> TunnelFluidModel::channelCatalog() const {
  std::vector<railcosim::core::ChannelInfo> cat;
  for (const auto& name : probeNames()) cat.push_back({name + "_p_pa", "Pa"});
  for (const auto& car : spec_.train.cars) {
    for (const char* axis : {"fx", "fy", "fz"}) cat.push_back({car.name + "_" + axis + "_n", "N"});
    for (const char* axis : {"mx", "my", "mz"}) {
      cat.push_back({car.name + "_" + axis + "_nm", "N*m"});
    }
  }
  return cat;
}

void TunnelFluidModel::saveState(railcosim::core::StateWriter& out) const {
  out.put("fluid.t_s", state_.time_s);
  std::vector<double> lags;
  for (const CarState& c : state_.cars) {
    lags.insert(lags.end(),
                {c.lagY.output(), c.lagY.lastInput(), c.lagZ.output(), c.lagZ.lastInput()});
  }
  out.put("fluid.lags", lags);
  out.put("fluid.buffeting", std::vector<double>{state_.buffeting.lift, state_.buffeting.side});
  out.put("fluid.loads", railcosim::core::flatten(state_.loads));
  out.put("fluid.inputs", railcosim::core::flatten(inputs_));
  out.put("fluid.channels", channels_);
  out.putInteger("fluid.tunnel_flow", flow_ ? 1 : 0);
  if (!flow_) return;
  const TunnelFlowSolver::State& f = flow_->state();
  out.put("flow.mass", f.mass);
  out.put("flow.momentum", f.momentum);
  out.put("flow.energy", f.energy);
  out.put("flow.portals", std::vector<double>{f.phi_left_m_s, f.phi_right_m_s});
  out.put("flow.wall_memory", f.wall_memory);
  out.put("flow.wall_shear", f.wall_shear);
  out.put("flow.shaft_velocity", f.shaft_velocity_m_s);
  for (const AirshaftWaveHistory& w : f.shaft_waves) {
    out.put("flow.shaft_wave_times", w.time_s);
    out.put("flow.shaft_waves_up", w.up_pa);
    out.put("flow.shaft_waves_down", w.down_pa);
  }
  out.put("flow.t_s", f.time_s);
  out.putInteger("flow.substeps", static_cast<std::int64_t>(f.substeps));
}

void TunnelFluidModel::restoreState(railcosim::core::StateReader& in) {
  hasFlowAtStepEnd_ = false;
  hasFlowAhead_ = false;
  const std::size_t n = state_.cars.size();
  state_.time_s = in.number("fluid.t_s");
  const std::vector<double> lags = in.numbers("fluid.lags", static_cast<long>(4 * n));
  for (std::size_t k = 0; k < n; ++k) {
    state_.cars[k].lagY.restore(lags[4 * k], lags[4 * k + 1]);
    state_.cars[k].lagZ.restore(lags[4 * k + 2], lags[4 * k + 3]);
  }
  const std::vector<double> b = in.numbers("fluid.buffeting", 2);
  state_.buffeting.lift = b[0];
  state_.buffeting.side = b[1];
  state_.loads = railcosim::core::toLoads(
      in.vector("fluid.loads", static_cast<long>(n * railcosim::core::kLoadsPerBody)));
  inputs_ = railcosim::core::toKinematics(
      in.vector("fluid.inputs", static_cast<long>(n * railcosim::core::kKinematicsPerBody)));
  channels_ = in.numbers("fluid.channels", static_cast<long>(channels_.size()));
  if ((in.integer("fluid.tunnel_flow") != 0) != flow_.has_value()) {
    in.fail("saved with another fluid environment (tunnel flow on/off)");
  }
  if (flow_) {
    TunnelFlowSolver::State f = flow_->state();
    const auto cells = static_cast<long>(f.mass.size());
    f.mass = in.numbers("flow.mass", cells);
    f.momentum = in.numbers("flow.momentum", cells);
    f.energy = in.numbers("flow.energy", cells);
    const std::vector<double> p = in.numbers("flow.portals", 2);
    f.phi_left_m_s = p[0];
    f.phi_right_m_s = p[1];
    f.wall_memory = in.numbers("flow.wall_memory", static_cast<long>(f.wall_memory.size()));
    f.wall_shear = in.numbers("flow.wall_shear", static_cast<long>(f.wall_shear.size()));
    f.shaft_velocity_m_s =
        in.numbers("flow.shaft_velocity", static_cast<long>(f.shaft_velocity_m_s.size()));
    for (AirshaftWaveHistory& w : f.shaft_waves) {
      w.time_s = in.numbers("flow.shaft_wave_times");
      w.up_pa = in.numbers("flow.shaft_waves_up", static_cast<long>(w.time_s.size()));
      w.down_pa = in.numbers("flow.shaft_waves_down", static_cast<long>(w.time_s.size()));
    }
    f.time_s = in.number("flow.t_s");
    f.substeps = static_cast<std::uint64_t>(in.integer("flow.substeps"));
    flow_->setState(f);
  }
  saveCheckpoint();
}

}  // namespace railcosim::fluid::core
