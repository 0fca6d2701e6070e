#pragma once

// Included by the OpenFOAM function object (wmake, C++11): standard types only, no DDS.
#include <memory>
#include <string>
#include <vector>

#include "openfoam_fluid_node/bridge/BridgeCommand.hpp"
#include "openfoam_fluid_node/bridge/TimeFolderCheckpoint.hpp"

namespace railcosim {
namespace openfoam {
namespace bridge {

/// The fluid role of a coupled run (docs/protocol.md) for an OpenFOAM solver: starts
/// dds::SolverNode<FluidModel> on its own thread and exchanges steps with the OpenFOAM time
/// loop (call sequence: construct with the loads at t0; then next() -> run the step ->
/// answer(loads, probes) -> next() ... until next() returns Finish or Abort; a Checkpoint or
/// Prune command is answered with answerCheckpoint()). One per process (MPI
/// rank 0). Throws std::runtime_error with a one-line message on bad arguments or timeouts.
class CouplingBridge {
 public:
  /// arguments: the node command line as fluid_node takes it (--run-id ID --domain N
  /// --transport T --name NAME ...); carNames in car order; initialLoads: 6 per car;
  /// probeNames and initialProbes [Pa, gauge] of the pressure probes (may be empty).
  /// timeout_s bounds every wait of the OpenFOAM side and of the protocol thread on it.
  /// start: the checkpoint time folder the run started from (ok = false: none, or one an MPI
  /// rank could not take, with start.error; a restart then fails, with that error if any). The
  /// environment variable RAILCOSIM_RESTART_ERROR (set by openfoam_fluid_node when it could not
  /// start the run from the checkpoint the coupler asks for) makes a restart fail with its text.
  CouplingBridge(const std::string& arguments, const std::vector<std::string>& carNames,
                 const std::vector<double>& initialLoads,
                 const std::vector<std::string>& probeNames,
                 const std::vector<double>& initialProbes, double timeout_s,
                 const TimeFolderCheckpoint& start);
  ~CouplingBridge();
  CouplingBridge(const CouplingBridge&) = delete;
  CouplingBridge& operator=(const CouplingBridge&) = delete;

  /// Waits for the next command of the coupler.
  BridgeCommand next();
  /// The step just advanced: loads (force [N] and moment about the CG [N m], 6 per car) and
  /// probe pressures [Pa, gauge].
  void answer(const std::vector<double>& loads, const std::vector<double>& probes);
  /// The Checkpoint (or Prune) command is done: what was written, or ok = false and why.
  void answerCheckpoint(const TimeFolderCheckpoint& result);
  /// The OpenFOAM side is ending (a fatal solver error, exit()): the protocol thread's wait for
  /// the step's loads fails at once, it reports the failure and ends; waits for it. Idempotent.
  void abandon();
  /// Waits for the protocol thread to end; its exit code (docs/protocol.md exit codes).
  int join();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bridge
}  // namespace openfoam
}  // namespace railcosim
