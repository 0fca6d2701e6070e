#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "common/core/BodySets.hpp"
#include "common/core/ChannelInfo.hpp"
#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"
#include "common/core/StepInfo.hpp"

namespace railcosim::core {

/// A physics model in one coupling role, driven by a protocol adapter (dds::SolverNode).
///
/// Call sequence: outputs() once for the initial state (and setInitialInputs() if the coupler
/// sends the other side's initial output), then per step n:
/// saveCheckpoint(); { restoreCheckpoint(); setInputs(u_k); advance(step); outputs(); } for every
/// sub-iteration k; then acceptStep(step) and channelValues(). finish() at the end.
/// advance() must be deterministic: the same inputs from the same checkpoint give bit-identical
/// outputs. Input and Output are KinematicsSet / LoadSet (see FluidModel, DynamicsModel).
/// Restart (docs/restart.md): after acceptStep(), saveState() writes everything the model needs
/// to go on; a model built from the same case and given restoreState() must then continue
/// bit-identically (its outputs(), channelValues() and every later step).
template <class Input, class Output>
class CoupledModel {
 public:
  virtual ~CoupledModel() = default;

  virtual void setInputs(const Input& input) = 0;
  /// The other role's initial output (the coupled input at t0), before step 0. Models that
  /// interpolate their input over a step keep it as the start-of-step value.
  virtual void setInitialInputs(const Input& input) { (void)input; }
  /// Advances the state from step.t_s to step.endTime() with the inputs last set.
  virtual void advance(const StepInfo& step) = 0;
  /// Outputs at the current state time.
  virtual Output outputs() const = 0;
  virtual void saveCheckpoint() = 0;
  virtual void restoreCheckpoint() = 0;
  /// The whole state after an accepted step, for a restart in another process. A model without
  /// restart support keeps this default: its node reports the checkpoint as not saved.
  virtual void saveState(StateWriter& out) const {
    (void)out;
    throw std::logic_error("this model cannot save its state for a restart");
  }
  /// Replaces the state of a freshly built model by a saved one (the same records, in order).
  virtual void restoreState(StateReader& in) { in.fail("this model cannot restore a saved state"); }
  /// After a checkpoint was saved: the coupler keeps no checkpoint of a step before `step`, so
  /// state the model keeps outside its state file for those (the OpenFOAM node's time folders)
  /// may go. The node deletes its own state files of those steps itself.
  virtual void discardStatesBefore(std::uint32_t step) { (void)step; }
  /// Called after each answer is published, before the next sample is read: work for a later
  /// step that does not depend on the inputs may go here (the tunnel flow's look-ahead), off the
  /// coupling's critical path. It must change no output and no state a redo or the next step
  /// starts from (only what they would compute, bit for bit).
  virtual void afterAnswer() {}
  /// Called once the coupler has accepted the step; the state stays at step.endTime().
  virtual void acceptStep(const StepInfo& step) { (void)step; }

  virtual std::vector<ChannelInfo> channelCatalog() const { return {}; }
  /// Values in catalog order for the last accepted step.
  virtual std::vector<double> channelValues() const { return {}; }
  /// End of run: flush any outputs the model writes itself.
  virtual void finish(bool aborted) { (void)aborted; }
};

/// Fluid role: gets the applied body kinematics, computes the aerodynamic loads.
using FluidModel = CoupledModel<KinematicsSet, LoadSet>;
/// Dynamics role: gets the applied aerodynamic loads, solves the body kinematics.
using DynamicsModel = CoupledModel<LoadSet, KinematicsSet>;

}  // namespace railcosim::core
