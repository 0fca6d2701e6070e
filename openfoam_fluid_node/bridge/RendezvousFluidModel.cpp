#include "openfoam_fluid_node/bridge/RendezvousFluidModel.hpp"

#include "common/core/CheckpointError.hpp"
#include "openfoam_fluid_node/bridge/TimeFolderRecords.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace railcosim::openfoam::bridge {

RendezvousFluidModel::RendezvousFluidModel(StepRendezvous& rendezvous, core::LoadSet initialLoads,
                                           std::vector<std::string> carNames,
                                           std::vector<std::string> probeNames,
                                           std::vector<double> initialProbes,
                                           TimeFolderCheckpoint start, std::string restartError)
    : rendezvous_(rendezvous),
      loads_(std::move(initialLoads)),
      carNames_(std::move(carNames)),
      probeNames_(std::move(probeNames)),
      probes_(std::move(initialProbes)),
      start_(std::move(start)),
      restartError_(std::move(restartError)) {}

void RendezvousFluidModel::advance(const core::StepInfo& step) {
  if (input_.size() != loads_.size()) {
    throw std::runtime_error("openfoam_fluid_node: " + std::to_string(input_.size()) +
                             " bodies in the applied kinematics, the OpenFOAM case has " +
                             std::to_string(loads_.size()) + " cars");
  }
  BridgeCommand c;
  c.kind = BridgeCommand::Kind::Advance;
  c.restoreFirst = advanced_;
  c.step = step.step;
  c.iteration = step.iteration;
  c.t_s = step.t_s;
  c.dt_s = step.dt_s;
  const Eigen::VectorXd k = core::flatten(input_);
  c.kinematics.assign(k.data(), k.data() + k.size());
  rendezvous_.post(std::move(c));
  std::vector<double> loads;
  std::vector<double> probes;
  rendezvous_.awaitAnswer(loads, probes);
  if (loads.size() != loads_.size() * core::kLoadsPerBody || probes.size() != probes_.size()) {
    throw std::runtime_error("openfoam_fluid_node: wrong number of values from OpenFOAM");
  }
  probes_ = probes;
  loads_ = core::toLoads(
      Eigen::Map<const Eigen::VectorXd>(loads.data(), static_cast<Eigen::Index>(loads.size())));
  advanced_ = true;
}

void RendezvousFluidModel::saveState(core::StateWriter& out) const {
  BridgeCommand c;
  c.kind = BridgeCommand::Kind::Checkpoint;
  rendezvous_.post(std::move(c));
  const TimeFolderCheckpoint f = rendezvous_.awaitCheckpoint();
  if (!f.ok) throw std::runtime_error(f.error);
  TimeFolderRecords::put(out, f);
  out.put("loads", core::flatten(loads_));
  out.put("probes", probes_);
}

void RendezvousFluidModel::restoreState(core::StateReader& in) {
  // openfoam_restart_point's message names the state file and the time folder already.
  if (!restartError_.empty()) throw core::CheckpointError(restartError_);
  const TimeFolderCheckpoint f = TimeFolderRecords::get(in);
  const std::string& name = f.timeName;
  const double t = f.time_s;
  const std::int64_t ranks = f.ranks;
  const std::uint64_t digest = f.digest;
  const std::string folder = "time folder " + name + " (t = " + std::to_string(t) + " s)";
  if (!start_.ok && !start_.error.empty()) {
    // The OpenFOAM side started from the folder but a rank could not take it (its own line).
    in.fail(start_.error);
  }
  if (!start_.ok) {
    in.fail("the OpenFOAM run did not start from the checkpoint's " + folder +
            " (start the node with openfoam_fluid_node, which chooses it)");
  }
  if (start_.timeName != name || std::memcmp(&start_.time_s, &t, sizeof t) != 0) {
    in.fail("the OpenFOAM run started from time folder " + start_.timeName +
            ", the checkpoint is " + folder);
  }
  if (ranks != start_.ranks) {
    in.fail("the " + folder + " was written by " + std::to_string(ranks) +
            " MPI ranks, this run has " + std::to_string(start_.ranks) +
            " (keep fluid.openfoam.processes of the first run)");
  }
  if (digest != start_.digest) {
    in.fail("the " + folder +
            " is not the one the checkpoint wrote (digest mismatch: a file "
            "is truncated, damaged, missing or extra)");
  }
  const Eigen::VectorXd l =
      in.vector("loads", static_cast<long>(loads_.size() * core::kLoadsPerBody));
  loads_ = core::toLoads(l);
  probes_ = in.numbers("probes", static_cast<long>(probes_.size()));
  advanced_ = false;
}

void RendezvousFluidModel::discardStatesBefore(std::uint32_t step) {
  BridgeCommand c;
  c.kind = BridgeCommand::Kind::Prune;
  c.step = step;
  rendezvous_.post(std::move(c));
  const TimeFolderCheckpoint f = rendezvous_.awaitCheckpoint();
  if (!f.ok) throw std::runtime_error(f.error);
}

void RendezvousFluidModel::finish(bool aborted) {
  BridgeCommand c;
  c.kind = aborted ? BridgeCommand::Kind::Abort : BridgeCommand::Kind::Finish;
  c.reason = aborted ? "the coupler aborted the run" : "";
  rendezvous_.post(std::move(c));
}

std::vector<core::ChannelInfo> RendezvousFluidModel::channelCatalog() const {
  std::vector<core::ChannelInfo> cat;
  for (const auto& name : probeNames_) cat.push_back({name + "_p_pa", "Pa"});
  for (const auto& car : carNames_) {
    for (const char* axis : {"fx", "fy", "fz"}) cat.push_back({car + "_" + axis + "_n", "N"});
    for (const char* axis : {"mx", "my", "mz"}) cat.push_back({car + "_" + axis + "_nm", "N*m"});
  }
  return cat;
}

std::vector<double> RendezvousFluidModel::channelValues() const {
  std::vector<double> v = probes_;
  for (const auto& l : loads_) {
    v.insert(v.end(), l.force.data(), l.force.data() + 3);
    v.insert(v.end(), l.moment.data(), l.moment.data() + 3);
  }
  return v;
}

}  // namespace railcosim::openfoam::bridge
