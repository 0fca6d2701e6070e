#pragma once

#include <vector>

#include "common/core/CoupledModel.hpp"
#include "examples/verification/VerificationSettings.hpp"

namespace railcosim::verification {

/// The structure of the verification problem in the dynamics role: independent single-DOF
/// oscillators per body and DOF, integrated with the Newmark average-acceleration rule
/// (gamma = 1/2, beta = 1/4; Newmark 1959, second order, unconditionally stable). The applied
/// load of the step is taken at t_n+1 (the fluid's load is an implicit function of the motion).
class StructureModel final : public core::DynamicsModel {
 public:
  explicit StructureModel(VerificationSettings settings);

  void setInputs(const core::LoadSet& loads) override { loads_ = loads; }
  void advance(const core::StepInfo& step) override;
  core::KinematicsSet outputs() const override { return state_; }
  void saveCheckpoint() override { checkpoint_ = state_; }
  void restoreCheckpoint() override { state_ = checkpoint_; }
  /// Restart: the oscillators' motion, the last applied loads and the time.
  void saveState(core::StateWriter& out) const override {
    out.put("structure.t_s", time_s_);
    out.put("structure.motion", core::flatten(state_));
    out.put("structure.loads", core::flatten(loads_));
  }
  void restoreState(core::StateReader& in) override {
    const auto n = static_cast<long>(state_.size());
    time_s_ = in.number("structure.t_s");
    state_ = core::toKinematics(
        in.vector("structure.motion", n * static_cast<long>(core::kKinematicsPerBody)));
    loads_ =
        core::toLoads(in.vector("structure.loads", n * static_cast<long>(core::kLoadsPerBody)));
    checkpoint_ = state_;
  }
  std::vector<core::ChannelInfo> channelCatalog() const override;
  std::vector<double> channelValues() const override;

 private:
  double forcing(std::size_t body, int dof, double t_s) const;

  VerificationSettings settings_;
  core::LoadSet loads_;
  core::KinematicsSet state_;
  core::KinematicsSet checkpoint_;
  double time_s_ = 0.0;
};

}  // namespace railcosim::verification
