#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "openfoam_fluid_node/bridge/BridgeCommand.hpp"
#include "openfoam_fluid_node/bridge/TimeFolderCheckpoint.hpp"

namespace railcosim::openfoam::bridge {

/// Hand-off between the protocol thread (dds::SolverNode driving RendezvousFluidModel) and the
/// OpenFOAM time loop: the protocol thread posts a command and waits for the loads of the
/// advanced step; the OpenFOAM thread takes the command, runs the step and answers. close()
/// ends both waits (the protocol thread has ended). Every wait has a timeout.
class StepRendezvous {
 public:
  explicit StepRendezvous(std::chrono::milliseconds timeout) : timeout_(timeout) {}

  /// Protocol thread: post a command (Advance, Finish, Abort, Checkpoint or Prune).
  void post(BridgeCommand command);
  /// Protocol thread: wait for the answer to the last Advance (its loads and probe values);
  /// throws on timeout or close.
  void awaitAnswer(std::vector<double>& loads, std::vector<double>& probes);
  /// Protocol thread: wait for the answer to the last Checkpoint or Prune; throws on timeout or
  /// close.
  TimeFolderCheckpoint awaitCheckpoint();
  /// Protocol thread, at its end: later takes return Finish (exit code 0) or Abort.
  void close(int exitCode, const std::string& reason);

  /// OpenFOAM side has ended (solver error, process exit): awaitAnswer() throws at once.
  void abandon();

  /// OpenFOAM thread: wait for the next command; throws on timeout.
  BridgeCommand take();
  /// OpenFOAM thread: the loads of the advanced step, 6 per car (force, moment), and the
  /// probe pressures [Pa, gauge].
  void answer(std::vector<double> loads, std::vector<double> probes);
  /// OpenFOAM thread: the answer to a Checkpoint or Prune command.
  void answerCheckpoint(TimeFolderCheckpoint result);

 private:
  std::chrono::milliseconds timeout_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool commandReady_ = false;
  BridgeCommand command_;
  bool loadsReady_ = false;
  std::vector<double> loads_;
  std::vector<double> probes_;
  bool checkpointReady_ = false;
  TimeFolderCheckpoint checkpoint_;
  bool closed_ = false;
  bool abandoned_ = false;
  int exitCode_ = 0;
  std::string closeReason_;
};

}  // namespace railcosim::openfoam::bridge
