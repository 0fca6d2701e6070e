#include "dynamics_node/core/vehicle/ArkodeIntegrator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_butcher_dirk.h>
#include <nvector/nvector_serial.h>

#include "dynamics_node/core/vehicle/SerialVectorOps.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

void check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("ARKODE: ") + what + " failed (" + std::to_string(flag) +
                             ")");
}

}  // namespace

ArkodeIntegrator::ArkodeIntegrator(int size, Rhs rhs, const IntegratorSettings& settings,
                                   const Eigen::VectorXd& absTol, int nq, int ns)
    : n_(size), rhs_(std::move(rhs)), settings_(settings), newton_(size, nq, ns) {
  if (settings_.substeps < 1) throw std::invalid_argument("integrator: substeps must be >= 1");
  if (absTol.size() != n_) throw std::invalid_argument("integrator: tolerance size");
  check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
  y_ = N_VNew_Serial(n_, ctx_);
  absTol_ = N_VNew_Serial(n_, ctx_);
  // Before ARKStepCreate: every work vector ARKODE clones from y_ gets these operations.
  SerialVectorOps::install(y_);
  SerialVectorOps::install(absTol_);
  for (int i = 0; i < n_; ++i) {
    NV_Ith_S(y_, i) = 0.0;
    NV_Ith_S(absTol_, i) = absTol[i];
  }
  arkode_ = ARKStepCreate(nullptr, &ArkodeIntegrator::rhsCallback, 0.0, y_, ctx_);
  if (arkode_ == nullptr) throw std::runtime_error("ARKODE: ARKStepCreate failed");
  check(ARKStepSetUserData(arkode_, this), "SetUserData");
  check(ARKStepSVtolerances(arkode_, settings_.relTol, absTol_), "SVtolerances");
  check(ARKStepSetTableNum(arkode_, ARKODE_ARK324L2SA_DIRK_4_2_3, ARKODE_ERK_NONE), "SetTableNum");
  check(ARKStepSetMaxNonlinIters(arkode_, settings_.maxNewtonIterations), "SetMaxNonlinIters");
  // Stage predictor: ARKODE's maximum-order interpolant of the previous fixed step (method 1).
  // After the reset at the start of each coupling step there is no previous step and ARKODE
  // predicts trivially, so the result stays a function of (t_n, y_n) (bit-identical redo). With the
  // flexible track it saves a fifth of the Newton iterations (docs/vehicle.md §5).
  check(ARKStepSetPredictorMethod(arkode_, 1), "SetPredictorMethod");
  // Ours in the first fixed step of an advance (advance(), above); a no-op elsewhere.
  check(ARKStepSetStagePredictFn(arkode_, &ArkodeIntegrator::predictCallback), "SetStagePredictFn");
  // A convergence failure is returned to the caller, which retries (TrainDynamicsModel::advance)
  // and counts it (stats().convergenceFailures); ARKODE's own message for it would only be noise.
  check(ARKStepSetErrHandlerFn(
            arkode_, [](int, const char*, const char*, char*, void*) {}, nullptr),
        "SetErrHandlerFn");

  ls_ = SUNLinSolNewEmpty(ctx_);
  if (ls_ == nullptr) throw std::runtime_error("SUNDIALS: SUNLinSolNewEmpty failed");
  ls_->content = this;
  ls_->ops->gettype = &ArkodeIntegrator::lsType;
  ls_->ops->setup = &ArkodeIntegrator::lsSetup;
  ls_->ops->solve = &ArkodeIntegrator::lsSolve;
  check(ARKStepSetLinearSolver(arkode_, ls_, nullptr), "SetLinearSolver");
  newton_.setJacobian(Eigen::MatrixXd::Zero(n_, n_));
}

ArkodeIntegrator::~ArkodeIntegrator() {
  ARKStepFree(&arkode_);
  if (ls_ != nullptr) {
    ls_->content = nullptr;
    SUNLinSolFreeEmpty(ls_);
  }
  N_VDestroy(absTol_);
  N_VDestroy(y_);
  SUNContext_Free(&ctx_);
}

void ArkodeIntegrator::setJacobian(const Eigen::MatrixXd& jacobian) {
  newton_.setJacobian(jacobian);
}

void ArkodeIntegrator::saveState(core::StateWriter& out) const {
  // The fixed step in use: set once and kept while later steps' h differ in their last bits.
  out.put("integrator.h_s", lastH_);
  out.put("integrator.jacobian", newton_.jacobian());
  // The predictor's history: the start point of the committed step and its end time.
  out.putInteger("integrator.history", history_.valid ? 1 : 0);
  if (history_.valid) {
    out.put("integrator.history_t_s", history_.t_s);
    out.put("integrator.history_end_s", historyEnd_s_);
    out.put("integrator.history_y", history_.y);
    out.put("integrator.history_f", history_.f);
  }
  out.put("integrator.stats", std::vector<double>{static_cast<double>(stats_.steps),
                                                  static_cast<double>(stats_.rhsEvaluations),
                                                  static_cast<double>(stats_.newtonIterations),
                                                  static_cast<double>(stats_.factorizations),
                                                  static_cast<double>(stats_.convergenceFailures)});
}

void ArkodeIntegrator::restoreState(core::StateReader& in) {
  const double h = in.number("integrator.h_s");
  if (h > 0.0) check(ARKStepSetFixedStep(arkode_, h), "SetFixedStep");
  lastH_ = h;
  setJacobian(in.matrix("integrator.jacobian", n_, n_));
  const auto history = in.integer("integrator.history");
  if (history != 0 && history != 1) in.fail("integrator.history must be 0 or 1");
  history_.valid = history == 1;
  if (history_.valid) {
    history_.t_s = in.number("integrator.history_t_s");
    historyEnd_s_ = in.number("integrator.history_end_s");
    history_.y = in.vector("integrator.history_y", n_);
    history_.f = in.vector("integrator.history_f", n_);
  }
  start_.valid = false;
  const std::vector<double> s = in.numbers("integrator.stats", 5);
  stats_.steps = static_cast<long>(s[0]);
  stats_.rhsEvaluations = static_cast<long>(s[1]);
  stats_.newtonIterations = static_cast<long>(s[2]);
  stats_.factorizations = static_cast<long>(s[3]);
  stats_.convergenceFailures = static_cast<long>(s[4]);
}

int ArkodeIntegrator::rhsCallback(double t, N_Vector y, N_Vector ydot, void* self) {
  auto* me = static_cast<ArkodeIntegrator*>(self);
  ++me->stats_.rhsEvaluations;
  me->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  for (int i = 0; i < me->n_; ++i) {
    if (!std::isfinite(NV_Ith_S(ydot, i))) return 1;  // recoverable: ARKODE reports failure
  }
  if (me->captureStart_) {
    // ARKODE's first evaluation after the reset is f(t0, y0); anything else: no predictor.
    me->captureStart_ = false;
    const double* yy = N_VGetArrayPointer(y);
    const bool atStart = t == me->start_.t_s && std::equal(yy, yy + me->n_, me->start_.y.data());
    if (atStart) {
      me->start_.f = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(ydot), me->n_);
      me->start_.valid = true;
    }
  }
  return 0;
}

int ArkodeIntegrator::predictCallback(double t, N_Vector zpred, void* self) {
  auto* me = static_cast<ArkodeIntegrator*>(self);
  if (!me->predict_ || !me->start_.valid) return 0;  // ARKODE's own predictor
  // Cubic Hermite through (t_a, y_a, f_a) and (t_b, y_b, f_b), at s = (t − t_a)/Δ > 1.
  const StartPoint& a = me->history_;
  const StartPoint& b = me->start_;
  const double span = b.t_s - a.t_s;
  const double s = (t - a.t_s) / span;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2.0 * s3 - 3.0 * s2 + 1.0, h10 = (s3 - 2.0 * s2 + s) * span;
  const double h01 = -2.0 * s3 + 3.0 * s2, h11 = (s3 - s2) * span;
  double* z = N_VGetArrayPointer(zpred);
  for (int i = 0; i < me->n_; ++i) {
    z[i] = h00 * a.y[i] + h10 * a.f[i] + h01 * b.y[i] + h11 * b.f[i];
  }
  return 0;
}

void ArkodeIntegrator::commitStep() {
  if (!start_.valid) {
    history_.valid = false;
    return;
  }
  history_ = start_;
  historyEnd_s_ = lastEnd_s_;
}

SUNLinearSolver_Type ArkodeIntegrator::lsType(SUNLinearSolver) {
  return SUNLINEARSOLVER_MATRIX_EMBEDDED;
}

int ArkodeIntegrator::lsSetup(SUNLinearSolver, SUNMatrix) {
  return 0;  // ARKODE does not call it for matrix-embedded solvers; lsSolve selects the LU
}

int ArkodeIntegrator::lsSolve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, double) {
  auto* me = static_cast<ArkodeIntegrator*>(S->content);
  double gamma = 0.0;
  if (ARKStepGetCurrentGamma(me->arkode_, &gamma) != ARK_SUCCESS) return -1;
  if (!me->newton_.select(gamma, me->stats_.factorizations)) return -1;
  ++me->stats_.newtonIterations;
  me->newton_.solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
  return 0;
}

bool ArkodeIntegrator::advance(double t0_s, double t1_s, Eigen::VectorXd& y) {
  const double h = (t1_s - t0_s) / settings_.substeps;
  if (!(h > 0.0)) throw std::invalid_argument("integrator: t1 must be after t0");
  for (int i = 0; i < n_; ++i) NV_Ith_S(y_, i) = y[i];
  check(ARKStepReset(arkode_, t0_s, y_), "Reset");
  start_.valid = false;
  start_.t_s = t0_s;
  start_.y = y;
  captureStart_ = true;
  // The committed step must have ended at t0 (to rounding of the coupler's step times) and lie
  // before it.
  const bool usable = history_.valid &&
                      std::fabs(historyEnd_s_ - t0_s) <= 1e-9 * std::max(1.0, std::fabs(t0_s)) &&
                      history_.t_s < t0_s;
  // t1 − t0 of equal coupling steps differs in its last bits as t grows; taking each such h
  // would give a new γ, a new LU and a new cache entry (memory and time growing with the run).
  if (!(std::fabs(h - lastH_) <= 1e-9 * h)) {
    check(ARKStepSetFixedStep(arkode_, h), "SetFixedStep");
    lastH_ = h;
  }
  double t = t0_s;
  for (int k = 0; k < settings_.substeps; ++k) {
    predict_ = usable && k == 0;
    const int flag = ARKStepEvolve(arkode_, t1_s, y_, &t, ARK_ONE_STEP);
    predict_ = false;
    captureStart_ = false;
    if (flag < 0) {
      start_.valid = false;
      ++stats_.convergenceFailures;
      return false;
    }
    ++stats_.steps;
  }
  for (int i = 0; i < n_; ++i) y[i] = NV_Ith_S(y_, i);
  lastEnd_s_ = t1_s;
  return true;
}

}  // namespace railcosim::dynamics::vehicle
