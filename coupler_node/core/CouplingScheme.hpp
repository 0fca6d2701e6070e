#pragma once

#include <memory>

#include <Eigen/Core>

#include "coupler_node/core/Acceleration.hpp"
#include "coupler_node/core/ConvergenceMeasure.hpp"
#include "coupler_node/core/CouplerSettings.hpp"
#include "coupler_node/core/CouplingTransport.hpp"
#include "coupler_node/core/DivergenceMonitor.hpp"
#include "coupler_node/core/Predictor.hpp"
#include "coupler_node/core/StepReport.hpp"

namespace railcosim::coupler::core {

/// The time loop of one run, independent of the transport: per step the coupling mode's
/// exchanges (docs/protocol.md §3), the serial (Gauss-Seidel, fluid first) or parallel (Jacobi)
/// sub-iterations with predictor, acceleration, convergence and divergence checks.
///
/// Serial: the fixed point is on the kinematics x (applied to the fluid); loads pass through
/// unchanged; h = kinematics solved by the dynamics. Parallel: x = [kinematics; loads] applied to
/// fluid and dynamics at once, h = [solved kinematics; computed loads].
class CouplingScheme {
 public:
  CouplingScheme(const CouplerSettings& settings, CouplingTransport& transport);

  /// The solvers' initial outputs (t = 0): history of the predictor.
  void initialize(const railcosim::core::KinematicsSet& kinematics,
                  const railcosim::core::LoadSet& loads);
  /// Runs physical step n from t_n = n dt; throws CouplingError on divergence.
  StepReport advance(unsigned step);
  /// Restart: what carries from step to step (last accepted values, predictor histories, the
  /// acceleration's history), after a step was accepted. The divergence monitor and the
  /// convergence measures start every step afresh.
  void saveState(railcosim::core::StateWriter& out) const;
  void restoreState(railcosim::core::StateReader& in);

 private:
  StepReport advanceSinglePass(const railcosim::core::StepInfo& info);
  StepReport advanceSerial(const railcosim::core::StepInfo& info);
  /// The previous sub-iteration of a serial step: iterate, the dynamics' answer, its loads.
  struct LastIterate {
    const Eigen::VectorXd& x;
    const Eigen::VectorXd& h;
    const Eigen::VectorXd& loads;
  };
  /// coupling.accept_on_loads: after the fluid answered iterate k > 0, accepts the step (r gets
  /// the dynamics' answer to iterate k-1 and the loads it used) when the estimated loads
  /// residual of the fixed point is below the loads tolerance; false: iterate on as usual.
  bool acceptOnLoads(StepReport& r, int k, double wallFluid_s, const LastIterate& last,
                     const Eigen::VectorXd& x, const Eigen::VectorXd& wK,
                     const Eigen::VectorXd& wL);
  StepReport advanceParallel(const railcosim::core::StepInfo& info);
  void finishStep(StepReport& report, const railcosim::core::StepInfo& info);
  /// Divergence check, convergence test and (unless done) the next iterate x for sub-iteration
  /// rec.iteration with output h; records rec; returns true when the step is finished.
  bool closeIteration(StepReport& r, IterationRecord rec, const railcosim::core::StepInfo& info,
                      double residual, Eigen::VectorXd& x, const Eigen::VectorXd& h);

  const CouplerSettings& settings_;
  CouplingTransport& transport_;
  std::unique_ptr<Acceleration> acceleration_;
  Predictor kinematicsPredictor_;
  Predictor loadsPredictor_;
  ConvergenceMeasure kinematicsMeasure_;
  ConvergenceMeasure loadsMeasure_;
  DivergenceMonitor divergence_;
  railcosim::core::KinematicsSet lastKinematics_;
  railcosim::core::LoadSet lastLoads_;
};

/// Builds the acceleration of the settings.
std::unique_ptr<Acceleration> makeAcceleration(const AccelerationSettings& settings);

}  // namespace railcosim::coupler::core
