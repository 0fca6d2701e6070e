#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nvector.h>
#include <Eigen/Core>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"
#include "dynamics_node/core/vehicle/IntegratorSettings.hpp"
#include "dynamics_node/core/vehicle/NewtonMatrixSolver.hpp"

namespace railcosim::dynamics::vehicle {

/// Counters of the integration, cumulative.
struct IntegratorStats {
  long steps = 0;
  long rhsEvaluations = 0;
  long newtonIterations = 0;
  long factorizations = 0;
  long convergenceFailures = 0;
};

/// SUNDIALS ARKODE (ARKStep, implicit ESDIRK ARK3(2)4L[2]SA, L-stable, 3rd order; Kennedy &
/// Carpenter 2003) with a fixed step h = Δt/substeps per macro step, for ẏ = f(t, y).
///
/// Why ARKODE and not CVODE here: a one-step method carries no history between macro steps, so
/// ARKStepReset at (t_n, y_n) before every attempt costs nothing and a redo from a checkpoint is
/// bit-identical; BDF would restart at order 1 with a small step after every CVodeReInit. The
/// Newton matrix I − γJ uses a Jacobian J that is only refreshed on request, and with the fixed
/// step γ = h·a_ii is the same in every step, so its LU factorisation (Eigen, dense) is cached
/// by γ and reused across steps: the linear solver is a SUNDIALS "matrix-embedded" solver
/// (NewtonMatrixSolver: reduced to the velocity block where the state is [q, v, s], sparse).
/// Steps are taken in ARK_ONE_STEP mode without a stop time so that h is never clipped.
class ArkodeIntegrator {
 public:
  using Rhs = std::function<void(double t_s, const double* y, double* ydot)>;

  /// nq, ns: the state is y = [q (nq), v (nq), s (ns)] with q̇ = v (MultibodySystem), which
  /// lets the Newton systems be reduced to nq unknowns; nq = 0: no such structure.
  ArkodeIntegrator(int size, Rhs rhs, const IntegratorSettings& settings,
                   const Eigen::VectorXd& absTol, int nq = 0, int ns = 0);
  ~ArkodeIntegrator();
  ArkodeIntegrator(const ArkodeIntegrator&) = delete;
  ArkodeIntegrator& operator=(const ArkodeIntegrator&) = delete;

  /// Sets the Jacobian used in the Newton matrix (drops the cached factorisations).
  void setJacobian(const Eigen::MatrixXd& jacobian);
  /// Integrates y from t0 to t1 in `substeps` fixed steps, starting from a reset. Returns false
  /// on a Newton convergence failure (y is then undefined).
  ///
  /// Stage predictor of the first fixed step (docs/vehicle.md §5): after the reset ARKODE has no
  /// history and would start Newton from y(t0). Where a step has been committed (commitStep())
  /// that ended at t0, the stages of the first fixed step start instead from the cubic Hermite
  /// polynomial through (t_a, y_a, f_a), the start of the committed step, and (t0, y0, f0),
  /// extrapolated to the stage time (f0 = f(t0, y0), ARKODE's first evaluation after the reset).
  /// Only the start of Newton changes; the result is a function of (t0, y0) and the committed
  /// history, so a redo gives the same bits and a restart (saveState) continues bit-identically.
  bool advance(double t0_s, double t1_s, Eigen::VectorXd& y);
  /// The last successful advance() becomes the history for the predictor of an advance from its
  /// end time (call when the coupling step is accepted).
  void commitStep();
  /// Forgets the history (the state was set from outside).
  void dropHistory() { history_.valid = false; }
  const IntegratorStats& stats() const { return stats_; }
  /// Restart: the integrator's history across macro steps: the fixed step and the Jacobian in
  /// use (every advance() starts from a reset), and the counters.
  void saveState(core::StateWriter& out) const;
  void restoreState(core::StateReader& in);

 private:
  static int rhsCallback(double t, N_Vector y, N_Vector ydot, void* self);
  static int predictCallback(double t, N_Vector zpred, void* self);
  static SUNLinearSolver_Type lsType(SUNLinearSolver);
  static int lsSetup(SUNLinearSolver S, SUNMatrix);
  static int lsSolve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, double tol);

  int n_;
  Rhs rhs_;
  IntegratorSettings settings_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  N_Vector absTol_ = nullptr;
  void* arkode_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  NewtonMatrixSolver newton_;  // factorisations by γ, exact
  IntegratorStats stats_;
  double lastH_ = 0.0;
  /// A point of the trajectory with its derivative: start of an advance.
  struct StartPoint {
    bool valid = false;
    double t_s = 0.0;
    Eigen::VectorXd y, f;
  };
  StartPoint start_;           // of the advance in progress / the last successful one
  double lastEnd_s_ = 0.0;     // end time of the last successful advance
  bool captureStart_ = false;  // the next right-hand side is f(t0, y0)
  StartPoint history_;         // start of the committed step (predictor)
  double historyEnd_s_ = 0.0;
  bool predict_ = false;  // in the first fixed step of an advance with a usable history
};

}  // namespace railcosim::dynamics::vehicle
