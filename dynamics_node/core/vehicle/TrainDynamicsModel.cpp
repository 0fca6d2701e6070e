#include "dynamics_node/core/vehicle/TrainDynamicsModel.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ostream>
#include <stdexcept>

#include "dynamics_node/core/vehicle/EquilibriumSolver.hpp"
#include "dynamics_node/core/vehicle/FdJacobian.hpp"
#include "dynamics_node/core/vehicle/TrainBuilder.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

constexpr int kCarChannels = 13;
constexpr int kWheelChannels = 4;
constexpr int kChannelsPerCar = kCarChannels + 8 * kWheelChannels;

}  // namespace

TrainDynamicsModel::TrainDynamicsModel(const TrainSpec& spec,
                                       std::shared_ptr<const WheelRailSetup> wheelRail,
                                       std::shared_ptr<const track::TrackIrregularity> irregularity,
                                       const DynamicsSettings& settings)
    : spec_(spec),
      settings_(settings),
      wheelRail_(std::move(wheelRail)),
      irregularity_(std::move(irregularity)) {
  sys_ = TrainBuilder::build(spec_, wheelRail_->contact(), layout_);
  const std::size_t nCars = layout_.cars.size();
  loadsStart_.assign(6 * nCars, 0.0);
  loadsEnd_.assign(6 * nCars, 0.0);

  // Equilibrium on the ideal track, then the irregularity faded in ahead of the train.
  const Equilibrium eq = EquilibriumSolver::solve(*sys_);
  yEq_ = eq.state;
  y_ = yEq_;
  yNominal_ = yEq_;
  double xFirst = -1e300, xLast = 1e300;
  for (const ContactWheelset& w : sys_->wheelsets()) {
    xFirst = std::max(xFirst, w.x_m);
    xLast = std::min(xLast, w.x_m);
  }
  const double rampStart = spec_.headTrackX0_m + xFirst;
  if (irregularity_) {
    sys_->setIrregularity(irregularity_, spec_.headTrackX0_m, rampStart, settings_.rampLength_m);
  }
  fullyRampedTime_s_ =
      (rampStart + settings_.rampLength_m - spec_.headTrackX0_m - xLast) / spec_.speed_mps;

  std::vector<WheelRecord> rec = wheelForces();
  for (const WheelRecord& r : rec) staticLoad_.push_back(r.force.force_N.z());

  Eigen::VectorXd atol(sys_->stateSize());
  const int nq = sys_->nq();
  for (int i = 0; i < sys_->stateSize(); ++i) {
    atol[i] = i < nq       ? settings_.integrator.absTolPosition
              : i < 2 * nq ? settings_.integrator.absTolVelocity
                           : settings_.integrator.absTolInternal;
  }
  for (int c : sys_->cyclic()) atol[c] = 1e3;  // spin angle: no force depends on it
  integrator_ = std::make_unique<ArkodeIntegrator>(
      sys_->stateSize(),
      [this](double t, const double* y, double* ydot) {
        double loads[6 * 64];
        loadsAt(t, loads);
        sys_->rhs(t, y, ydot, loads);
      },
      settings_.integrator, atol, sys_->nq(), sys_->ns());
  jacobianEq_ = FdJacobian::compute(*sys_, 0.0, yEq_, nullptr);
  integrator_->setJacobian(jacobianEq_);
  jacobianRest_ = jacobianEq_;
  sys_->addContactJacobian(0.0, yEq_, jacobianRest_, -1.0);
  if (nCars > 64) throw std::invalid_argument("vehicle: at most 64 cars");
  channels_.assign(kChannelsPerCar * nCars, 0.0);
  computeChannels();
}

void TrainDynamicsModel::setInputs(const core::LoadSet& loads) {
  if (loads.size() != layout_.cars.size()) {
    throw std::invalid_argument("dynamics: expected loads for " +
                                std::to_string(layout_.cars.size()) + " bodies, got " +
                                std::to_string(loads.size()));
  }
  for (std::size_t c = 0; c < loads.size(); ++c) {
    for (int i = 0; i < 3; ++i) {
      loadsEnd_[6 * c + static_cast<std::size_t>(i)] = loads[c].force[i];
      loadsEnd_[6 * c + 3 + static_cast<std::size_t>(i)] = loads[c].moment[i];
    }
  }
}

void TrainDynamicsModel::setInitialInputs(const core::LoadSet& loads) {
  setInputs(loads);
  loadsStart_ = loadsEnd_;
  // Before the first step: start in the static equilibrium under these loads (issue 12 item 5),
  // so steady loads excite nothing. It becomes the nominal of the outputs: the initial outputs
  // (step −1, published before these loads were known) were 0, and the coupled kinematics must
  // not jump between step −1 and step 0 (a jump broke the parallel scheme's step 0).
  const bool anyLoad =
      std::any_of(loadsEnd_.begin(), loadsEnd_.end(), [](double v) { return v != 0.0; });
  if (!anyLoad || acceptedSteps_ != 0 || t_ != 0.0) return;
  y_ = EquilibriumSolver::solve(*sys_, 0.0, 30, loadsEnd_.data()).state;
  yNominal_ = y_;
  integrator_->dropHistory();
  if (yCheck_.size() != 0 && tCheck_ == t_) yCheck_ = y_;  // a checkpoint of this instant
  integrator_->setJacobian(FdJacobian::compute(*sys_, 0.0, y_, loadsEnd_.data()));
  computeChannels();
}

void TrainDynamicsModel::loadsAt(double t_s, double* out) const {
  const double w = settings_.loadInterpolation == LoadInterpolation::Hold || stepDt_s_ <= 0.0
                       ? 1.0
                       : std::clamp((t_s - stepStart_s_) / stepDt_s_, 0.0, 1.0);
  for (std::size_t i = 0; i < loadsEnd_.size(); ++i) {
    out[i] = loadsStart_[i] + w * (loadsEnd_[i] - loadsStart_[i]);
  }
}

void TrainDynamicsModel::advance(const core::StepInfo& step) {
  if (std::fabs(step.t_s - t_) > 1e-9 * std::max(1.0, std::fabs(t_))) {
    throw std::logic_error("dynamics: advance from t = " + std::to_string(step.t_s) +
                           " but the state is at t = " + std::to_string(t_));
  }
  stepStart_s_ = step.t_s;
  stepDt_s_ = step.dt_s;
  Eigen::VectorXd y = y_;
  if (!integrator_->advance(step.t_s, step.endTime(), y)) {
    // Re-linearise at the start of the step and retry: a function of (t_n, y_n) only, so a
    // redo of this step from its checkpoint gives the same bits.
    // The contact part only (the rest of the model is linear but for the bump stops, which get
    // the full Jacobian in the last attempt): a fraction of a full FdJacobian.
    integrator_->setJacobian(contactRelinearised(step.t_s, y_));
    y = y_;
    if (!integrator_->advance(step.t_s, step.endTime(), y)) {
      // Then in 4, then 16 pieces, re-linearised at the start of each: a contact that closes
      // within the step (flange on a light flexible rail) changes the Newton matrix by more than
      // the fixed Jacobian can follow (docs/vehicle.md §5). Still a function of (t_n, y_n).
      bool done = false;
      for (int attempt = 0; attempt < 3 && !done; ++attempt) {
        const int pieces = attempt == 0 ? 4 : 16;
        y = y_;
        done = true;
        for (int k = 0; k < pieces && done; ++k) {
          const double t0 = step.t_s + step.dt_s * k / pieces;
          const double t1 =
              k + 1 == pieces ? step.endTime() : step.t_s + step.dt_s * (k + 1) / pieces;
          integrator_->setJacobian(attempt < 2 ? contactRelinearised(t0, y)
                                               : FdJacobian::compute(*sys_, t0, y, nullptr));
          done = integrator_->advance(t0, t1, y);
        }
      }
      if (!done) {
        throw std::runtime_error("dynamics: Newton iteration failed in step " +
                                 std::to_string(step.step) + " at t = " + std::to_string(step.t_s) +
                                 " s");
      }
    }
  }
  y_ = y;
  t_ = step.endTime();
}

const TrainDynamicsModel::Derived& TrainDynamicsModel::derived() const {
  double loads[6 * 64];
  loadsAt(t_, loads);
  const std::size_t nLoads = loadsEnd_.size();
  Derived& d = derived_;
  const std::size_t n = static_cast<std::size_t>(y_.size());
  if (d.valid && d.t_s == t_ && static_cast<std::size_t>(d.y.size()) == n &&
      std::memcmp(d.y.data(), y_.data(), n * sizeof(double)) == 0 &&
      std::memcmp(d.loads.data(), loads, nLoads * sizeof(double)) == 0) {
    return d;
  }
  d.valid = false;
  d.t_s = t_;
  d.y = y_;
  d.loads.assign(loads, loads + nLoads);
  d.ydot.resize(y_.size());
  d.records.resize(2 * sys_->wheelsets().size());
  sys_->rhs(t_, y_.data(), d.ydot.data(), loads, d.records.data());
  d.valid = true;
  return d;
}

core::KinematicsSet TrainDynamicsModel::outputs() const {
  const Eigen::VectorXd& ydot = derived().ydot;
  const int nq = sys_->nq();
  core::KinematicsSet out(layout_.cars.size());
  for (std::size_t c = 0; c < layout_.cars.size(); ++c) {
    const auto& dof = sys_->frames()[static_cast<std::size_t>(layout_.cars[c].body)].dof;
    for (std::size_t i = 1; i < 6; ++i) {
      out[c].pos[static_cast<Eigen::Index>(i)] = y_[dof[i]] - yNominal_[dof[i]];
      out[c].vel[static_cast<Eigen::Index>(i)] = y_[nq + dof[i]];
      out[c].acc[static_cast<Eigen::Index>(i)] = ydot[nq + dof[i]];
    }
  }
  return out;
}

void TrainDynamicsModel::saveCheckpoint() {
  yCheck_ = y_;
  tCheck_ = t_;
  loadsEndCheck_ = loadsEnd_;
}

void TrainDynamicsModel::restoreCheckpoint() {
  if (yCheck_.size() == 0) throw std::logic_error("dynamics: restore without a checkpoint");
  y_ = yCheck_;
  t_ = tCheck_;
  loadsEnd_ = loadsEndCheck_;
}

void TrainDynamicsModel::setState(const Eigen::VectorXd& y) {
  if (y.size() != y_.size()) throw std::invalid_argument("dynamics: state size");
  y_ = y;
  integrator_->dropHistory();
}

void TrainDynamicsModel::setSpeed(double speed_mps) {
  if (irregularity_) {
    throw std::logic_error("dynamics: the speed can only change on the ideal track");
  }
  if (!(speed_mps > 0.0)) throw std::invalid_argument("dynamics: speed must be > 0");
  sys_->setSpeed(speed_mps);
  derived_.valid = false;
  integrator_->dropHistory();
  spec_.speed_mps = speed_mps;
  for (CarStatistics& s : stats_) s.setSpeed(speed_mps);  // the 2 m windows (EN 14363)
  relinearise();
}

std::vector<WheelRecord> TrainDynamicsModel::wheelForces() const {
  return derived().records;
}

void TrainDynamicsModel::acceptStep(const core::StepInfo& step) {
  integrator_->commitStep();  // the stage predictor of the next step starts from this one
  loadsStart_ = loadsEnd_;
  stepDt_s_ = 0.0;
  computeChannels();
  ++acceptedSteps_;
  if (t_ >= fullyRampedTime_s_) record(step.dt_s);
  const int every = settings_.integrator.jacobianRefreshSteps;
  if (every > 0 && acceptedSteps_ % every == 0) relinearise();
}

void TrainDynamicsModel::finish(bool aborted) {
  if (aborted || summaryOut_ == nullptr || acceptedSteps_ == 0) return;
  writeSummaryCsv(summary(), *summaryOut_);
}

Eigen::MatrixXd TrainDynamicsModel::contactRelinearised(double t_s,
                                                        const Eigen::VectorXd& y) const {
  Eigen::MatrixXd J = jacobianRest_;
  sys_->addContactJacobian(t_s, y, J, 1.0);
  return J;
}

void TrainDynamicsModel::relinearise() {
  integrator_->setJacobian(contactRelinearised(t_, y_));
}

std::vector<core::ChannelInfo> TrainDynamicsModel::channelCatalog() const {
  std::vector<core::ChannelInfo> cat;
  const char* pts[3] = {"front", "mid", "rear"};
  for (const CarSpec& car : spec_.cars) {
    const std::string n = car.name + "_";
    for (const char* p : pts) cat.push_back({n + "floor_" + p + "_az_m_s2", "m/s^2"});
    for (const char* p : pts) cat.push_back({n + "floor_" + p + "_ay_m_s2", "m/s^2"});
    cat.push_back({n + "body_y_m", "m"});
    cat.push_back({n + "body_z_m", "m"});
    cat.push_back({n + "body_roll_rad", "rad"});
    cat.push_back({n + "body_pitch_rad", "rad"});
    cat.push_back({n + "body_yaw_rad", "rad"});
    cat.push_back({n + "bogie1_ay_m_s2", "m/s^2"});
    cat.push_back({n + "bogie2_ay_m_s2", "m/s^2"});
    for (int w = 0; w < 4; ++w) {
      for (const char* side : {"left", "right"}) {
        const std::string wn = n + "ws" + std::to_string(w + 1) + "_" + side + "_";
        cat.push_back({wn + "Q_N", "N"});
        cat.push_back({wn + "P_N", "N"});
        cat.push_back({wn + "Q_over_P", "-"});
        cat.push_back({wn + "dP_over_P", "-"});
      }
    }
  }
  return cat;
}

void TrainDynamicsModel::computeChannels() {
  const Derived& d = derived();
  const Eigen::VectorXd& ydot = d.ydot;
  const std::vector<WheelRecord>& rec = d.records;
  const int nq = sys_->nq();
  for (std::size_t c = 0; c < layout_.cars.size(); ++c) {
    const TrainLayout::Car& car = layout_.cars[c];
    double* ch = channels_.data() + kChannelsPerCar * c;
    const auto& dof = sys_->frames()[static_cast<std::size_t>(car.body)].dof;
    const double ay = ydot[nq + dof[1]], az = ydot[nq + dof[2]];
    const double ar = ydot[nq + dof[3]], ap = ydot[nq + dof[4]], aw = ydot[nq + dof[5]];
    const double xs[3] = {car.bogieSemiSpacing_m - car.floorInset_m, 0.0,
                          -(car.bogieSemiSpacing_m - car.floorInset_m)};
    const double zf = car.floorHeight_m - car.cgHeight_m;
    for (int k = 0; k < 3; ++k) {
      // a = ü + θ̈ × r, r = (x, 0, z_floor − z_cg).
      ch[k] = az - ap * xs[k];
      ch[3 + k] = ay + aw * xs[k] - ar * zf;
    }
    for (int k = 0; k < 5; ++k) {
      ch[6 + k] = y_[dof[static_cast<std::size_t>(k + 1)]] -
                  yNominal_[dof[static_cast<std::size_t>(k + 1)]];
    }
    for (int b = 0; b < 2; ++b) {
      const auto& bd =
          sys_->frames()[static_cast<std::size_t>(car.bogies[static_cast<std::size_t>(b)])].dof;
      ch[11 + b] = ydot[nq + bd[1]];
    }
    for (int w = 0; w < 4; ++w) {
      for (int side = 0; side < 2; ++side) {
        const std::size_t idx =
            2 * static_cast<std::size_t>(car.wheelsets[static_cast<std::size_t>(w)]) +
            static_cast<std::size_t>(side);
        const double Q = rec[idx].force.force_N.y();
        const double P = rec[idx].force.force_N.z();
        double* wc = ch + kCarChannels + kWheelChannels * (2 * w + side);
        wc[0] = Q;
        wc[1] = P;
        wc[2] = std::fabs(Q) / std::max(P, 1.0);
        wc[3] = (staticLoad_[idx] - P) / staticLoad_[idx];
      }
    }
  }
}

void TrainDynamicsModel::record(double dt_s, bool addSample) {
  const std::size_t nCars = layout_.cars.size();
  if (stats_.empty()) {
    stepDtOfStatistics_s_ = dt_s;
    for (std::size_t c = 0; c < nCars; ++c) {
      std::array<double, 8> p0{};
      for (std::size_t w = 0; w < 4; ++w) {
        for (std::size_t side = 0; side < 2; ++side) {
          p0[2 * w + side] =
              staticLoad_[2 * static_cast<std::size_t>(layout_.cars[c].wheelsets[w]) + side];
        }
      }
      stats_.emplace_back(spec_.cars[c].name, dt_s, p0, spec_.speed_mps);
    }
  }
  if (!addSample) return;
  for (std::size_t c = 0; c < nCars; ++c) {
    const double* ch = channels_.data() + kChannelsPerCar * c;
    CarStatistics::Sample s;
    for (std::size_t k = 0; k < 3; ++k) {
      s.floorAz_m_s2[k] = ch[k];
      s.floorAy_m_s2[k] = ch[3 + k];
    }
    s.bodyY_m = ch[6];
    s.bodyZ_m = ch[7];
    s.bogieAy_m_s2 = {ch[11], ch[12]};
    for (std::size_t w = 0; w < 8; ++w) {
      s.lateral_N[w] = ch[kCarChannels + kWheelChannels * w];
      s.vertical_N[w] = ch[kCarChannels + kWheelChannels * w + 1];
    }
    stats_[c].add(s);
  }
}

std::vector<CarSummary> TrainDynamicsModel::summary() const {
  std::vector<CarSummary> out;
  for (std::size_t c = 0; c < layout_.cars.size(); ++c) {
    if (c < stats_.size()) {
      out.push_back(stats_[c].summary());
    } else {
      CarSummary s;
      s.name = spec_.cars[c].name;
      out.push_back(s);
    }
  }
  return out;
}

void TrainDynamicsModel::saveState(core::StateWriter& out) const {
  out.put("dynamics.t_s", t_);
  out.put("dynamics.y", y_);
  out.put("dynamics.y_nominal", yNominal_);
  out.put("dynamics.loads_start", loadsStart_);
  out.put("dynamics.loads_end", loadsEnd_);
  out.put("dynamics.channels", channels_);
  out.putInteger("dynamics.accepted_steps", acceptedSteps_);
  integrator_->saveState(out);
  out.putInteger("dynamics.statistics", static_cast<std::int64_t>(stats_.size()));
  if (!stats_.empty()) out.put("dynamics.statistics_dt_s", stepDtOfStatistics_s_);
  for (std::size_t c = 0; c < stats_.size(); ++c) {
    stats_[c].saveState(out, "dynamics.car" + std::to_string(c));
  }
}

void TrainDynamicsModel::restoreState(core::StateReader& in) {
  const long n = static_cast<long>(y_.size());
  const long nLoads = static_cast<long>(loadsEnd_.size());
  t_ = in.number("dynamics.t_s");
  y_ = in.vector("dynamics.y", n);
  yNominal_ = in.vector("dynamics.y_nominal", n);
  loadsStart_ = in.numbers("dynamics.loads_start", nLoads);
  loadsEnd_ = in.numbers("dynamics.loads_end", nLoads);
  channels_ = in.numbers("dynamics.channels", static_cast<long>(channels_.size()));
  acceptedSteps_ = static_cast<long>(in.integer("dynamics.accepted_steps"));
  integrator_->restoreState(in);
  const auto cars = in.integer("dynamics.statistics");
  stats_.clear();
  if (cars != 0) {
    if (cars != static_cast<std::int64_t>(layout_.cars.size())) {
      in.fail("statistics of " + std::to_string(cars) + " cars, the train has " +
              std::to_string(layout_.cars.size()));
    }
    stepDtOfStatistics_s_ = in.number("dynamics.statistics_dt_s");
    record(stepDtOfStatistics_s_, false);
    for (std::size_t c = 0; c < stats_.size(); ++c) {
      stats_[c].restoreState(in, "dynamics.car" + std::to_string(c));
    }
  }
  stepStart_s_ = t_;
  stepDt_s_ = 0.0;
}

}  // namespace railcosim::dynamics::vehicle
