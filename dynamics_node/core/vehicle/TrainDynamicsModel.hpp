#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/core/CoupledModel.hpp"
#include "dynamics_node/core/track/TrackIrregularity.hpp"
#include "dynamics_node/core/vehicle/ArkodeIntegrator.hpp"
#include "dynamics_node/core/vehicle/CarStatistics.hpp"
#include "dynamics_node/core/vehicle/CarSummary.hpp"
#include "dynamics_node/core/vehicle/DynamicsSettings.hpp"
#include "dynamics_node/core/vehicle/MultibodySystem.hpp"
#include "dynamics_node/core/vehicle/RideIndices.hpp"
#include "dynamics_node/core/vehicle/TrainLayout.hpp"
#include "dynamics_node/core/vehicle/TrainSpec.hpp"
#include "dynamics_node/core/vehicle/WheelRailSetup.hpp"

namespace railcosim::dynamics::vehicle {

/// The N-car vehicle–track model in the dynamics role of the coupling contract
/// (core::DynamicsModel; docs/vehicle.md).
///
/// Construction builds the multibody system (TrainBuilder), finds the static equilibrium on the
/// ideal track (EquilibriumSolver: the "nominal" of every output), linearises there (Jacobian
/// of the Newton matrix) and sets up the ARKODE integrator. setInitialInputs() with non-zero
/// loads moves the state and the nominal to the equilibrium under those loads. outputs(): per
/// car body at its CG, pos/vel/acc (x, y, z, roll, pitch, yaw) relative to the nominal; x is
/// prescribed, so its entries are 0. Inputs: aerodynamic force (track frame) and moment about the
/// car-body CG; the longitudinal force is reacted by the prescribed motion. advance() always
/// integrates from the current (t, y) with a reset integrator, so a redo from restoreCheckpoint()
/// is bit-identical.
class TrainDynamicsModel final : public core::DynamicsModel {
 public:
  TrainDynamicsModel(const TrainSpec& spec, std::shared_ptr<const WheelRailSetup> wheelRail,
                     std::shared_ptr<const track::TrackIrregularity> irregularity,
                     const DynamicsSettings& settings);

  void setInputs(const core::LoadSet& loads) override;
  void setInitialInputs(const core::LoadSet& loads) override;
  void advance(const core::StepInfo& step) override;
  core::KinematicsSet outputs() const override;
  void saveCheckpoint() override;
  void restoreCheckpoint() override;
  /// Restart: time, the whole state vector y (whatever DOFs the system has; its size is checked
  /// against the rebuilt system), the nominal, the loads of the step, channels, streamed
  /// statistics and the integrator's history (ArkodeIntegrator::saveState).
  void saveState(core::StateWriter& out) const override;
  void restoreState(core::StateReader& in) override;
  void acceptStep(const core::StepInfo& step) override;
  std::vector<core::ChannelInfo> channelCatalog() const override;
  std::vector<double> channelValues() const override { return channels_; }
  /// Writes the end-of-run summary (Sperling, maxima, bogie stability) to the stream set with
  /// setSummaryStream(), unless the run was aborted.
  void finish(bool aborted) override;
  void setSummaryStream(std::ostream* out) { summaryOut_ = out; }

  const MultibodySystem& system() const { return *sys_; }
  const TrainLayout& layout() const { return layout_; }
  const TrainSpec& spec() const { return spec_; }
  double time_s() const { return t_; }
  const Eigen::VectorXd& state() const { return y_; }
  /// Static equilibrium on the ideal track without loads.
  const Eigen::VectorXd& equilibrium() const { return yEq_; }
  /// The state the outputs are measured from: equilibrium(), or the equilibrium under the
  /// initial loads once setInitialInputs() gave non-zero loads before the first step.
  const Eigen::VectorXd& nominal() const { return yNominal_; }
  /// Replaces the state (tests: initial perturbations). Keeps the time.
  void setState(const Eigen::VectorXd& y);
  /// Changes the running speed from the next step on (critical-speed ramp, CriticalSpeedRunner).
  /// Only for the ideal track: the track position of a wheelset stays x0 + x + V t with the new
  /// V, so an irregularity would jump (throws if the model has one). The Jacobian is refreshed.
  void setSpeed(double speed_mps);
  /// Contact force of every wheel at the current state, 2 per wheelset (left, right).
  std::vector<WheelRecord> wheelForces() const;
  /// Static vertical load of each wheel at the equilibrium [N].
  const std::vector<double>& staticWheelLoads() const { return staticLoad_; }
  /// Indices over the accepted steps since the irregularity is fully faded in at every wheelset,
  /// streamed (CarStatistics): memory does not grow with the number of steps.
  std::vector<CarSummary> summary() const;
  const IntegratorStats& integratorStats() const { return integrator_->stats(); }
  /// Jacobian at the equilibrium (state matrix of the linearised model).
  const Eigen::MatrixXd& equilibriumJacobian() const { return jacobianEq_; }

 private:
  void loadsAt(double t_s, double* out) const;
  /// Right-hand side and wheel forces at the current (t, y) and the loads of that instant, kept
  /// until one of the three changes: outputs() after an advance and the channels of acceptStep()
  /// share one evaluation (bit for bit what each would compute on its own).
  struct Derived {
    bool valid = false;
    double t_s = 0.0;
    Eigen::VectorXd y, ydot;
    std::vector<double> loads;
    std::vector<WheelRecord> records;
  };
  const Derived& derived() const;
  void computeChannels();
  /// Adds the channels of the step just accepted to the statistics (created at the first call;
  /// addSample false: only created, for a restart).
  void record(double dt_s, bool addSample = true);
  void relinearise();
  /// The equilibrium Jacobian with its contact part re-evaluated at (t, y).
  Eigen::MatrixXd contactRelinearised(double t_s, const Eigen::VectorXd& y) const;

  TrainSpec spec_;
  DynamicsSettings settings_;
  std::shared_ptr<const WheelRailSetup> wheelRail_;
  std::shared_ptr<const track::TrackIrregularity> irregularity_;
  TrainLayout layout_;
  std::unique_ptr<MultibodySystem> sys_;
  std::unique_ptr<ArkodeIntegrator> integrator_;
  Eigen::VectorXd yEq_, yNominal_, y_;
  Eigen::MatrixXd jacobianEq_;
  Eigen::MatrixXd jacobianRest_;  // jacobianEq_ without its wheel–rail contact part
  double t_ = 0.0;
  double stepStart_s_ = 0.0, stepDt_s_ = 0.0;
  std::vector<double> loadsStart_, loadsEnd_;  // 6 per car
  // Checkpoint.
  Eigen::VectorXd yCheck_;
  double tCheck_ = 0.0;
  std::vector<double> loadsEndCheck_;
  // Accepted steps: channels of the last one, streamed statistics of all since the fade-in.
  std::vector<double> staticLoad_;
  std::vector<double> channels_;
  std::vector<CarStatistics> stats_;   // per car, created at the first recorded step
  double stepDtOfStatistics_s_ = 0.0;  // the step size they were created with
  long acceptedSteps_ = 0;
  double fullyRampedTime_s_ = 0.0;
  std::ostream* summaryOut_ = nullptr;
  mutable Derived derived_;
};

}  // namespace railcosim::dynamics::vehicle
