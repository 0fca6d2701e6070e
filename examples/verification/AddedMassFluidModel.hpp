#pragma once

#include "common/core/CoupledModel.hpp"
#include "examples/verification/VerificationSettings.hpp"

namespace railcosim::verification {

/// The "fluid" of the verification problem: F_fluid = -ma x'' - ca x' - ka x per body and DOF,
/// evaluated on the applied kinematics at the end of the step. Stateless, so a redo from the
/// checkpoint is trivially identical.
class AddedMassFluidModel final : public core::FluidModel {
 public:
  explicit AddedMassFluidModel(VerificationSettings settings);

  void setInputs(const core::KinematicsSet& kinematics) override { kinematics_ = kinematics; }
  void advance(const core::StepInfo& step) override;
  core::LoadSet outputs() const override { return loads_; }
  void saveCheckpoint() override {}
  void restoreCheckpoint() override {}
  /// Restart: stateless but for the last applied kinematics and the loads on them.
  void saveState(core::StateWriter& out) const override {
    out.put("added_mass.kinematics", core::flatten(kinematics_));
    out.put("added_mass.loads", core::flatten(loads_));
  }
  void restoreState(core::StateReader& in) override {
    const auto n = static_cast<long>(loads_.size());
    kinematics_ = core::toKinematics(
        in.vector("added_mass.kinematics", n * static_cast<long>(core::kKinematicsPerBody)));
    loads_ =
        core::toLoads(in.vector("added_mass.loads", n * static_cast<long>(core::kLoadsPerBody)));
  }
  std::vector<core::ChannelInfo> channelCatalog() const override;
  std::vector<double> channelValues() const override;

 private:
  VerificationSettings settings_;
  core::KinematicsSet kinematics_;
  core::LoadSet loads_;
};

}  // namespace railcosim::verification
