#pragma once

#include <memory>

#include "common/core/CoupledModel.hpp"
#include "coupler_node/core/CouplingTransport.hpp"

namespace railcosim::testing {

/// Runs the two models in the test process with the SolverNode call sequence (checkpoint at
/// BEGIN_STEP, restore before every redo), so the coupling scheme is tested without DDS.
class InProcessTransport final : public coupler::core::CouplingTransport {
 public:
  InProcessTransport(core::FluidModel& fluid, core::DynamicsModel& dynamics)
      : fluid_(fluid), dynamics_(dynamics) {}

  void beginStep(const core::StepInfo&) override {
    fluid_.saveCheckpoint();
    dynamics_.saveCheckpoint();
    fluidAdvanced_ = dynamicsAdvanced_ = false;
  }
  void sendKinematics(const core::StepInfo& step, const core::KinematicsSet& k) override {
    if (fluidAdvanced_) fluid_.restoreCheckpoint();
    fluid_.setInputs(k);
    fluid_.advance(step);
    fluidAdvanced_ = true;
    ++fluidSolves;
  }
  void sendLoads(const core::StepInfo& step, const core::LoadSet& l) override {
    if (dynamicsAdvanced_) dynamics_.restoreCheckpoint();
    dynamics_.setInputs(l);
    dynamics_.advance(step);
    dynamicsAdvanced_ = true;
    ++dynamicsSolves;
  }
  core::LoadSet receiveLoads(const core::StepInfo&) override { return fluid_.outputs(); }
  core::KinematicsSet receiveKinematics(const core::StepInfo&) override {
    return dynamics_.outputs();
  }
  void acceptStep(const core::StepInfo& step) override {
    fluid_.acceptStep(step);
    dynamics_.acceptStep(step);
  }

  int fluidSolves = 0;
  int dynamicsSolves = 0;

 private:
  core::FluidModel& fluid_;
  core::DynamicsModel& dynamics_;
  bool fluidAdvanced_ = false;
  bool dynamicsAdvanced_ = false;
};

}  // namespace railcosim::testing
