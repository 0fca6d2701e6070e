#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/core/CoupledModel.hpp"
#include "fluid_node/core/AdmittanceLag.hpp"
#include "fluid_node/core/CarLoadModel.hpp"
#include "fluid_node/core/FluidSpec.hpp"
#include "fluid_node/core/TunnelFlowSolver.hpp"
#include "fluid_node/core/WakeBuffeting.hpp"

namespace railcosim::fluid::core {

/// The fluid role of the coupling: the train's tunnel flow (or open air) and the quasi-steady
/// loads of every car, driven by the applied car-body kinematics.
///
/// Call sequence as core::CoupledModel. advance(step) takes the flow from step.t_s to
/// step.endTime() along the train's nominal path (constant speed; the car-body motions are
/// millimetres and do not change the tunnel flow) and evaluates the loads at the end time with the
/// kinematics last set. Loads: force [N] in the track frame on each car body, moment [N·m] about
/// its centre of gravity. Channels: gauge pressure of every probe [Pa], then the six loads of
/// every car.
class TunnelFluidModel final : public railcosim::core::FluidModel {
 public:
  explicit TunnelFluidModel(const FluidSpec& spec);

  void setInputs(const railcosim::core::KinematicsSet& input) override;
  void advance(const railcosim::core::StepInfo& step) override;
  railcosim::core::LoadSet outputs() const override { return state_.loads; }
  void saveCheckpoint() override;
  void restoreCheckpoint() override;
  /// Restart: the tunnel flow state, the load lags, the buffeting processes, loads, inputs and
  /// channels of the accepted step.
  void saveState(railcosim::core::StateWriter& out) const override;
  void restoreState(railcosim::core::StateReader& in) override;
  void acceptStep(const railcosim::core::StepInfo& step) override;
  /// The flow of the next step (same dt), from this step's end state: the next step's first
  /// advance then only evaluates the car loads (docs/performance.md §3).
  void afterAnswer() override;
  /// A look-ahead is computed and not yet taken by a step (for tests).
  bool lookAheadPending() const { return hasFlowAhead_; }
  std::vector<railcosim::core::ChannelInfo> channelCatalog() const override;
  std::vector<double> channelValues() const override { return channels_; }

  double time_s() const { return state_.time_s; }
  const FluidSpec& spec() const { return spec_; }
  /// Tunnel flow (nullptr in open air).
  const TunnelFlowSolver* flow() const { return flow_ ? &*flow_ : nullptr; }
  /// Gauge pressures of the probes (tunnel probes first, then train probes) now [Pa].
  std::vector<double> probePressures_pa() const;
  std::vector<std::string> probeNames() const;
  /// Nose-tip position now [m].
  double noseX_m() const { return noseX_m(state_.time_s); }
  double noseX_m(double t_s) const;

 private:
  /// Channel values (probe pressures, per-car loads) of the current state.
  void refreshChannels();
  struct CarState {
    AdmittanceLag lagY, lagZ;
  };
  /// Everything but the tunnel flow, whose live state is flow_ (checkpointed in flowCheckpoint_,
  /// so a step copies the flow state twice: save and restore; a redo once more, from
  /// flowAtStepEnd_).
  struct State {
    std::vector<CarState> cars;
    WakeBuffeting::State buffeting;
    railcosim::core::LoadSet loads;
    double time_s = 0.0;
  };

  /// Loads at the state time; advances the lags by dt (dt = 0: equilibrium start).
  void evaluateLoads(double dt_s, std::uint64_t step);
  /// Advances flow_ to tEnd, or takes the kept end state of this step (flowAtStepEnd_).
  void advanceFlowTo(double tEnd);
  double relativeAirSpeedAt(double x_m) const;

  FluidSpec spec_;
  std::optional<TunnelFlowSolver> flow_;
  std::vector<CarLoadModel> carModels_;
  WakeBuffeting buffeting_;
  railcosim::core::KinematicsSet inputs_;
  State state_;
  State checkpoint_;
  std::optional<TunnelFlowSolver::State> flowCheckpoint_;
  /// The flow at the end of the current step, kept from its first advance: the tunnel flow
  /// depends on the nominal train path only, not on the applied kinematics (docs/fluid.md), so
  /// a redo of the step (a coupling sub-iteration) takes it instead of advancing again — the
  /// same bits at a copy's cost. Cleared by saveCheckpoint (a new step) and restoreState.
  TunnelFlowSolver::State flowAtStepEnd_;
  bool hasFlowAtStepEnd_ = false;
  /// Look-ahead (afterAnswer): the flow one more step of lastDt_ after flowAtStepEnd_, computed
  /// by a copy of the solver; taken by the next step's advance when it starts at aheadFrom_s_
  /// and ends exactly at flowAhead_.time_s — the same computation from the same state, done
  /// while the coupler waits for the dynamics.
  std::optional<TunnelFlowSolver> lookahead_;
  TunnelFlowSolver::State flowAhead_;
  bool hasFlowAhead_ = false;
  double aheadFrom_s_ = 0.0;
  double lastDt_s_ = 0.0;
  std::uint32_t lastStep_ = 0;
  bool hasCheckpoint_ = false;
  std::vector<double> channels_;
};

}  // namespace railcosim::fluid::core
