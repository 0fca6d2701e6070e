#pragma once

#include <string>
#include <vector>

#include "common/core/CoupledModel.hpp"
#include "openfoam_fluid_node/bridge/StepRendezvous.hpp"
#include "openfoam_fluid_node/bridge/TimeFolderCheckpoint.hpp"

namespace railcosim::openfoam::bridge {

/// The fluid model that dds::SolverNode drives, standing for the OpenFOAM run: advance() hands
/// the applied kinematics to the OpenFOAM time loop (StepRendezvous) and waits for the loads of
/// the finished time step; restoring is done by the OpenFOAM side (BridgeCommand::restoreFirst).
/// Restart (docs/restart.md): saveState() has the OpenFOAM side write the time folder of the
/// accepted time and records its name, exact time, rank count and digest with the last loads
/// and probe values; restoreState() checks that the OpenFOAM run started from exactly that time
/// folder (`start`, what the function object found at its start) and takes the loads back.
/// Frames and units: docs/protocol.md §2 (track frame, moments about each car's CG).
/// Channels, as fluid_node's: <probe>_p_pa (gauge pressure) for every probe, then
/// <car>_{fx,fy,fz}_n and <car>_{mx,my,mz}_nm for every car, of the last answered step.
class RendezvousFluidModel final : public core::FluidModel {
 public:
  RendezvousFluidModel(StepRendezvous& rendezvous, core::LoadSet initialLoads,
                       std::vector<std::string> carNames, std::vector<std::string> probeNames,
                       std::vector<double> initialProbes, TimeFolderCheckpoint start,
                       std::string restartError);

  void setInputs(const core::KinematicsSet& input) override { input_ = input; }
  void advance(const core::StepInfo& step) override;
  core::LoadSet outputs() const override { return loads_; }
  void saveCheckpoint() override { advanced_ = false; }
  void restoreCheckpoint() override {}  // the next advance() restores if it already advanced
  void saveState(core::StateWriter& out) const override;
  void restoreState(core::StateReader& in) override;
  void discardStatesBefore(std::uint32_t step) override;
  void finish(bool aborted) override;
  std::vector<core::ChannelInfo> channelCatalog() const override;
  std::vector<double> channelValues() const override;

 private:
  StepRendezvous& rendezvous_;
  core::LoadSet loads_;
  core::KinematicsSet input_;
  std::vector<std::string> carNames_;
  std::vector<std::string> probeNames_;
  std::vector<double> probes_;  ///< [Pa] gauge, in probeNames_ order
  bool advanced_ = false;       ///< the OpenFOAM state has moved past the step start
  /// The time folder the OpenFOAM run started from (ok = false: not from a checkpoint's).
  TimeFolderCheckpoint start_;
  /// Why openfoam_fluid_node could not start the run from the checkpoint's time folder (empty:
  /// it could); a restart then fails with it.
  std::string restartError_;
};

}  // namespace railcosim::openfoam::bridge
