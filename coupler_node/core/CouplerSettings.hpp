#pragma once

#include <string>
#include <vector>

namespace railcosim::coupler::core {

/// coupling.mode: how fluid and dynamics interact (paper §4.1 comparisons).
enum class CouplingMode {
  None,      ///< no aerodynamic loads; the fluid is not needed
  OneWay,    ///< loads of the fluid on the rigid nominal motion, applied as known loads
  Explicit,  ///< one exchange per step (loosely coupled)
  Implicit,  ///< sub-iterations until convergence or the iteration cap (dual time stepping)
};

/// coupling.scheme: order of the solvers within a sub-iteration.
enum class SchemeKind {
  Serial,    ///< Gauss-Seidel, fluid first (the paper's order)
  Parallel,  ///< Jacobi: both solvers on iterate k at once
};

/// coupling.acceleration.
enum class AccelerationKind { Constant, Aitken, IqnIls };

/// coupling.predictor: extrapolation of the accepted values for sub-iteration 0.
enum class PredictorKind { Constant, Linear, Quadratic };

struct QuantityTolerance {
  double relative = 1e-6;  ///< ||W r|| / ||W h|| (block-scaled, dimensionless)
  double absolute = 0.0;   ///< RMS of the unscaled residual [SI]; 0 = not used
};

struct ConvergenceSettings {
  QuantityTolerance kinematics;
  QuantityTolerance loads;
  int minIterations = 1;
  int maxIterations = 50;
  /// coupling.accept_on_loads (serial implicit): accept a step once the fluid's answer to the
  /// dynamics' last motion changes the loads by less than the loads tolerance (estimated along
  /// the last update), without another dynamics advance (docs/protocol.md §4).
  bool acceptOnLoads = false;
};

struct AccelerationSettings {
  AccelerationKind kind = AccelerationKind::IqnIls;
  double relaxation =
      0.5;              ///< constant: omega; aitken: initial omega; iqn_ils: first-iteration omega
  int maxColumns = 50;  ///< iqn_ils: columns kept in the least-squares system
  int reuseSteps = 8;   ///< iqn_ils: past steps whose columns are reused
  double filterEpsilon = 1e-10;  ///< iqn_ils: QR filter threshold
};

struct DivergenceSettings {
  double growthFactor = 1e4;  ///< residual above this times the smallest of the step: diverged
  int growthIterations = 5;   ///< this many consecutive residual increases: diverged
};

/// coupling.checkpoint (docs/restart.md).
struct CheckpointSettings {
  unsigned long everySteps = 0;  ///< a checkpoint every this many accepted steps; 0 = none
  int keep = 2;                  ///< complete checkpoints kept, newest first
};

struct TimeoutSettings {
  double startup_s = 60.0;  ///< nodes must be READY within this
  double sample_s = 300.0;  ///< one answer of a solver must arrive within this
  double peer_s = 2.5;      ///< heartbeat silence after which a node is lost
};

/// The coupler's validated view of a case (sections run, coupling, launch; train.cars names).
struct CouplerSettings {
  std::string caseName;
  double t_end_s = 0.0;
  double dt_s = 0.0;
  CouplingMode mode = CouplingMode::Implicit;
  SchemeKind scheme = SchemeKind::Serial;
  ConvergenceSettings convergence;
  AccelerationSettings acceleration;
  PredictorKind predictor = PredictorKind::Linear;
  DivergenceSettings divergence;
  TimeoutSettings timeouts;
  CheckpointSettings checkpoint;
  double progressInterval_s = 2.0;  ///< wall seconds between progress lines in the log
  std::vector<std::string> bodies;  ///< train.cars names, 0 = head
  std::string fluidCommand;         ///< launch.fluid (run_case.sh default), may be empty
  std::string dynamicsCommand;      ///< launch.dynamics
  std::vector<std::string> notes;   ///< keys read but not used with these settings (logged)
  bool needsFluid() const { return mode != CouplingMode::None; }
  /// Number of physical steps: t_end_s / dt_s rounded to the nearest integer.
  unsigned steps() const;
};

std::string toString(CouplingMode m);
std::string toString(SchemeKind s);
std::string toString(AccelerationKind a);
std::string toString(PredictorKind p);

}  // namespace railcosim::coupler::core
