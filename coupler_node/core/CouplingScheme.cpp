#include "coupler_node/core/CouplingScheme.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "coupler_node/core/AitkenAcceleration.hpp"
#include "coupler_node/core/BlockScaling.hpp"
#include "coupler_node/core/ConstantRelaxation.hpp"
#include "coupler_node/core/CouplingError.hpp"
#include "coupler_node/core/IQNILSAcceleration.hpp"

namespace railcosim::coupler::core {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Eigen::VectorXd concat(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd out(a.size() + b.size());
  out << a, b;
  return out;
}

}  // namespace

std::unique_ptr<Acceleration> makeAcceleration(const AccelerationSettings& s) {
  switch (s.kind) {
    case AccelerationKind::Constant:
      return std::make_unique<ConstantRelaxation>(s.relaxation);
    case AccelerationKind::Aitken:
      return std::make_unique<AitkenAcceleration>(s.relaxation);
    case AccelerationKind::IqnIls:
      return std::make_unique<IQNILSAcceleration>(s.relaxation, s.maxColumns, s.reuseSteps,
                                                  s.filterEpsilon);
  }
  return nullptr;
}

CouplingScheme::CouplingScheme(const CouplerSettings& settings, CouplingTransport& transport)
    : settings_(settings),
      transport_(transport),
      acceleration_(makeAcceleration(settings.acceleration)),
      kinematicsPredictor_(settings.predictor),
      loadsPredictor_(settings.predictor),
      kinematicsMeasure_(settings.convergence.kinematics),
      loadsMeasure_(settings.convergence.loads),
      divergence_(settings.divergence) {}

void CouplingScheme::initialize(const railcosim::core::KinematicsSet& kinematics,
                                const railcosim::core::LoadSet& loads) {
  lastKinematics_ = kinematics;
  lastLoads_ = loads;
  kinematicsPredictor_.accept(railcosim::core::flatten(kinematics));
  loadsPredictor_.accept(railcosim::core::flatten(loads));
}

void CouplingScheme::saveState(railcosim::core::StateWriter& out) const {
  out.put("scheme.last_kinematics", railcosim::core::flatten(lastKinematics_));
  out.put("scheme.last_loads", railcosim::core::flatten(lastLoads_));
  kinematicsPredictor_.saveState(out, "scheme.kinematics_predictor");
  loadsPredictor_.saveState(out, "scheme.loads_predictor");
  acceleration_->saveState(out);
}

void CouplingScheme::restoreState(railcosim::core::StateReader& in) {
  const auto n = static_cast<long>(settings_.bodies.size());
  const long nK = n * static_cast<long>(railcosim::core::kKinematicsPerBody);
  const long nL = n * static_cast<long>(railcosim::core::kLoadsPerBody);
  lastKinematics_ = railcosim::core::toKinematics(in.vector("scheme.last_kinematics", nK));
  lastLoads_ = railcosim::core::toLoads(in.vector("scheme.last_loads", nL));
  kinematicsPredictor_.restoreState(in, "scheme.kinematics_predictor", nK);
  loadsPredictor_.restoreState(in, "scheme.loads_predictor", nL);
  // The accelerated vector: the kinematics (serial) or kinematics and loads (parallel).
  const bool joint =
      settings_.mode == CouplingMode::Implicit && settings_.scheme == SchemeKind::Parallel;
  acceleration_->restoreState(in, joint ? nK + nL : nK);
}

StepReport CouplingScheme::advance(unsigned step) {
  railcosim::core::StepInfo info = railcosim::core::StepInfo::onGrid(step, settings_.dt_s);
  const auto t0 = Clock::now();
  transport_.beginStep(info);
  StepReport report;
  if (settings_.mode != CouplingMode::Implicit) {
    report = advanceSinglePass(info);
  } else if (settings_.scheme == SchemeKind::Serial) {
    report = advanceSerial(info);
  } else {
    report = advanceParallel(info);
  }
  finishStep(report, info);
  report.wallStep_s = secondsSince(t0);
  report.wallCoupler_s = report.wallStep_s - report.wallFluid_s - report.wallDynamics_s;
  return report;
}

bool CouplingScheme::closeIteration(StepReport& r, IterationRecord rec,
                                    const railcosim::core::StepInfo& info, double residual,
                                    Eigen::VectorXd& x, const Eigen::VectorXd& h) {
  const unsigned k = rec.iteration;
  r.iterations = k + 1;
  if (divergence_.diverged(residual)) {
    r.records.push_back(rec);
    std::ostringstream os;
    os << "coupling diverged in step " << info.step << " (t = " << info.t_s
       << " s) at sub-iteration " << k << ": " << divergence_.reason() << " (acceleration "
       << toString(settings_.acceleration.kind) << ", relaxation "
       << settings_.acceleration.relaxation
       << "); use coupling.acceleration aitken or iqn_ils, or a smaller coupling.relaxation";
    throw CouplingError(os.str());
  }
  r.converged = static_cast<int>(k + 1) >= settings_.convergence.minIterations &&
                rec.kinematics.converged && rec.loads.converged;
  const bool done = r.converged || static_cast<int>(k + 1) == settings_.convergence.maxIterations;
  if (!done) x = acceleration_->next(x, h);
  rec.omega = acceleration_->omega();
  rec.columns = acceleration_->columns();
  r.records.push_back(rec);
  return done;
}

void CouplingScheme::finishStep(StepReport& report, const railcosim::core::StepInfo& info) {
  transport_.acceptStep(info);
  lastKinematics_ = report.kinematics;
  lastLoads_ = report.loads;
  kinematicsPredictor_.accept(railcosim::core::flatten(report.kinematics));
  loadsPredictor_.accept(railcosim::core::flatten(report.loads));
}

StepReport CouplingScheme::advanceSinglePass(const railcosim::core::StepInfo& info) {
  StepReport r;
  r.step = info.step;
  r.time_s = info.endTime();
  r.iterations = 1;
  r.converged = true;  // one pass by definition
  const std::size_t n = settings_.bodies.size();
  const Eigen::VectorXd wK =
      BlockScaling::kinematicsWeights(railcosim::core::flatten(lastKinematics_));
  const Eigen::VectorXd wL = BlockScaling::loadWeights(railcosim::core::flatten(lastLoads_));
  Eigen::VectorXd x = kinematicsPredictor_.predict();
  Eigen::VectorXd xLoads = loadsPredictor_.predict();
  railcosim::core::LoadSet loads(n);
  if (settings_.mode == CouplingMode::OneWay) x.setZero();  // rigid nominal motion
  if (settings_.mode != CouplingMode::None) {
    transport_.sendKinematics(info, railcosim::core::toKinematics(x));
    if (settings_.mode == CouplingMode::Explicit && settings_.scheme == SchemeKind::Parallel) {
      transport_.sendLoads(info, railcosim::core::toLoads(xLoads));
    }
    const auto tf = Clock::now();
    loads = transport_.receiveLoads(info);
    r.wallFluid_s = secondsSince(tf);
  }
  const bool parallel =
      settings_.mode == CouplingMode::Explicit && settings_.scheme == SchemeKind::Parallel;
  if (!parallel) transport_.sendLoads(info, loads);
  const auto td = Clock::now();
  r.kinematics = transport_.receiveKinematics(info);
  r.wallDynamics_s = secondsSince(td);
  r.loads = loads;
  IterationRecord rec;
  rec.wallFluid_s = r.wallFluid_s;
  rec.wallDynamics_s = r.wallDynamics_s;
  const Eigen::VectorXd h = railcosim::core::flatten(r.kinematics);
  rec.kinematics = kinematicsMeasure_.measure(h - x, h, wK);
  const Eigen::VectorXd l = railcosim::core::flatten(loads);
  rec.loads = loadsMeasure_.measure(
      parallel ? Eigen::VectorXd(l - xLoads) : Eigen::VectorXd::Zero(l.size()), l, wL);
  if (!railcosim::core::allFinite(r.kinematics) || !railcosim::core::allFinite(r.loads)) {
    throw CouplingError("non-finite values in step " + std::to_string(info.step));
  }
  r.records.push_back(rec);
  return r;
}

StepReport CouplingScheme::advanceSerial(const railcosim::core::StepInfo& info) {
  StepReport r;
  r.step = info.step;
  r.time_s = info.endTime();
  const Eigen::VectorXd wK =
      BlockScaling::kinematicsWeights(railcosim::core::flatten(lastKinematics_));
  const Eigen::VectorXd wL = BlockScaling::loadWeights(railcosim::core::flatten(lastLoads_));
  acceleration_->beginStep(wK);
  divergence_.beginStep();
  Eigen::VectorXd x = kinematicsPredictor_.predict();
  Eigen::VectorXd previousLoads;
  Eigen::VectorXd previousX, previousH;  // the last iterate and the dynamics' answer to it
  const int maxIt = settings_.convergence.maxIterations;
  for (int k = 0; k < maxIt; ++k) {
    railcosim::core::StepInfo it = info;
    it.iteration = static_cast<std::uint32_t>(k);
    const auto tf = Clock::now();
    transport_.sendKinematics(it, railcosim::core::toKinematics(x));
    r.loads = transport_.receiveLoads(it);
    const double wf = secondsSince(tf);
    if (k > 0 && settings_.convergence.acceptOnLoads &&
        acceptOnLoads(r, k, wf, LastIterate{previousX, previousH, previousLoads}, x, wK, wL)) {
      break;
    }
    const auto td = Clock::now();
    transport_.sendLoads(it, r.loads);
    r.kinematics = transport_.receiveKinematics(it);
    const double wd = secondsSince(td);
    r.wallFluid_s += wf;
    r.wallDynamics_s += wd;

    const Eigen::VectorXd h = railcosim::core::flatten(r.kinematics);
    const Eigen::VectorXd l = railcosim::core::flatten(r.loads);
    IterationRecord rec;
    rec.iteration = static_cast<unsigned>(k);
    rec.wallFluid_s = wf;
    rec.wallDynamics_s = wd;
    rec.kinematics = kinematicsMeasure_.measure(h - x, h, wK);
    if (k == 0) {
      rec.loads = loadsMeasure_.measure(Eigen::VectorXd::Zero(l.size()), l, wL);
      rec.loads.converged = rec.kinematics.converged;  // loads follow from the kinematics
    } else {
      rec.loads = loadsMeasure_.measure(l - previousLoads, l, wL);
    }
    previousLoads = l;
    previousX = x;
    previousH = h;
    if (closeIteration(r, rec, info, rec.kinematics.relative, x, h)) break;
  }
  acceleration_->endStep();
  return r;
}

bool CouplingScheme::acceptOnLoads(StepReport& r, int k, double wallFluid_s,
                                   const LastIterate& last, const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& wK, const Eigen::VectorXd& wL) {
  if (k + 1 < settings_.convergence.minIterations) return false;
  // The dynamics answered L_{k-1} = F(x_{k-1}) with h_{k-1}; the fixed point needs
  // F(h_{k-1}) = L_{k-1}. The fluid has just given L_k = F(x_k) with x_k - x_{k-1} along the
  // update, so to first order F(h_{k-1}) - L_{k-1} = (L_k - L_{k-1}) |h_{k-1} - x_{k-1}| /
  // |x_k - x_{k-1}| (block-scaled norms; exact for a fluid linear in the motion when the update
  // points at h_{k-1}, as a relaxed or a one-mode quasi-Newton update does).
  const double moved = (x - last.x).cwiseProduct(wK).norm();
  if (!(moved > 0.0)) return false;  // no update to estimate along
  const double gap = (last.h - last.x).cwiseProduct(wK).norm();
  const Eigen::VectorXd l = railcosim::core::flatten(r.loads);
  IterationRecord rec;
  rec.iteration = static_cast<unsigned>(k);
  rec.wallFluid_s = wallFluid_s;
  rec.loads = loadsMeasure_.measure((l - last.loads) * (gap / moved), last.loads, wL);
  if (!rec.loads.converged || !std::isfinite(rec.loads.relative)) return false;
  // Accepted: the dynamics keeps its answer to L_{k-1}, and the results report it with those
  // loads. The kinematics columns say how far the fluid's last input x_k lies from that answer.
  rec.kinematics = kinematicsMeasure_.measure(last.h - x, last.h, wK);
  r.loads = railcosim::core::toLoads(last.loads);
  r.wallFluid_s += wallFluid_s;
  r.iterations = static_cast<unsigned>(k + 1);
  r.converged = true;
  rec.omega = acceleration_->omega();
  rec.columns = acceleration_->columns();
  r.records.push_back(rec);
  return true;
}

StepReport CouplingScheme::advanceParallel(const railcosim::core::StepInfo& info) {
  StepReport r;
  r.step = info.step;
  r.time_s = info.endTime();
  const Eigen::VectorXd wK =
      BlockScaling::kinematicsWeights(railcosim::core::flatten(lastKinematics_));
  const Eigen::VectorXd wL = BlockScaling::loadWeights(railcosim::core::flatten(lastLoads_));
  const Eigen::Index nK = wK.size();
  const Eigen::Index nL = wL.size();
  acceleration_->beginStep(concat(wK, wL));
  divergence_.beginStep();
  Eigen::VectorXd x = concat(kinematicsPredictor_.predict(), loadsPredictor_.predict());
  const int maxIt = settings_.convergence.maxIterations;
  for (int k = 0; k < maxIt; ++k) {
    railcosim::core::StepInfo it = info;
    it.iteration = static_cast<std::uint32_t>(k);
    const auto t0 = Clock::now();
    transport_.sendKinematics(it, railcosim::core::toKinematics(x.head(nK)));
    transport_.sendLoads(it, railcosim::core::toLoads(x.tail(nL)));
    r.loads = transport_.receiveLoads(it);
    const double wf = secondsSince(t0);
    r.kinematics = transport_.receiveKinematics(it);
    const double wd = secondsSince(t0);  // both started at t0; the two answers overlap
    r.wallFluid_s += wf;
    r.wallDynamics_s += wd - wf;

    const Eigen::VectorXd h =
        concat(railcosim::core::flatten(r.kinematics), railcosim::core::flatten(r.loads));
    const Eigen::VectorXd res = h - x;
    IterationRecord rec;
    rec.iteration = static_cast<unsigned>(k);
    rec.wallFluid_s = wf;
    rec.wallDynamics_s = wd;
    rec.kinematics = kinematicsMeasure_.measure(res.head(nK), h.head(nK), wK);
    rec.loads = loadsMeasure_.measure(res.tail(nL), h.tail(nL), wL);
    const Eigen::VectorXd w = concat(wK, wL);
    const double hn = h.cwiseProduct(w).norm();
    const double joint = hn > 0.0 ? res.cwiseProduct(w).norm() / hn : res.norm();
    if (closeIteration(r, rec, info, joint, x, h)) break;
  }
  acceleration_->endStep();
  return r;
}

}  // namespace railcosim::coupler::core
