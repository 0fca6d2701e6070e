#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "common/core/BodySets.hpp"
#include "common/core/StateReader.hpp"
#include "coupler_node/core/CheckpointStore.hpp"
#include "coupler_node/core/CouplerSettings.hpp"
#include "coupler_node/core/StepReport.hpp"
#include "coupler_node/dds/CouplerExit.hpp"
#include "coupler_node/dds/CouplerRunOptions.hpp"
#include "coupler_node/dds/RunStats.hpp"
#include "coupler_node/output/ResultsWriter.hpp"

namespace railcosim::coupler::core {
class CouplingScheme;
}  // namespace railcosim::coupler::core

namespace railcosim::coupler::dds {

class ChannelCollector;
class CheckpointCoordinator;
class RunManifest;
struct CouplerEndpoints;
struct RunNodes;

/// One coupled run over DDS: publishes the case, waits for the solver nodes, runs the time
/// loop of CouplingScheme, writes the results folder after every step and ends the run with
/// FINISH or ABORT (reason in the log, on railcosim/control and in run.json). A results write
/// failure is an ABORT too, with run.json state "failed" and exit code ResultsWriteFailed.
/// Call sequence: constructor, run() once; the run's DDS entities live until the destructor.
/// (The run's parts are held by pointer so that this header includes no DDS headers.)
class CouplerApp {
 public:
  CouplerApp(core::CouplerSettings settings, CouplerRunOptions options);
  ~CouplerApp();
  CouplerApp(const CouplerApp&) = delete;
  CouplerApp& operator=(const CouplerApp&) = delete;
  /// The whole run; returns the exit code (CouplerExit).
  int run(const std::atomic<bool>& stop);

 private:
  using Clock = std::chrono::steady_clock;
  /// The solvers' initial outputs (iteration INITIAL_ITERATION).
  struct InitialState {
    railcosim::core::KinematicsSet kinematics;
    railcosim::core::LoadSet loads;
  };

  /// Restart: finds the checkpoint to go on from and continues the run's run.json and
  /// statistics; false (logged) if there is none to go on from.
  bool selectCheckpoint();
  /// Creates (a restart: reopens) the results folder; a new run writes case.yaml and run.json.
  void openResults();
  /// Publishes the case (on a restart with the checkpoint the nodes restore).
  void publishCase();
  /// Waits for the solver nodes and binds them: from then on only they are heard.
  void bindNodes(const std::atomic<bool>& stop);
  /// Receives the solvers' initial outputs and, unless restarting, forwards them.
  InitialState exchangeInitialState();
  /// Merges the nodes' channel catalogs into the results' channel columns.
  void declareChannels();
  /// The initial row (step -1); a restart instead cuts the results back to its checkpoint.
  void writeInitialState(const InitialState& initial);
  /// The accepted steps up to run.t_end_s.
  void runTimeLoop(const std::atomic<bool>& stop, const InitialState& initial);
  /// An accepted step whose results row is not yet written (its channels are on the way).
  struct PendingStep {
    unsigned n = 0;
    core::StepReport report;
  };
  /// Collects the pending steps' channels and writes their results rows, oldest first; each
  /// leaves `pending` before its row is written (a failed write is not tried again). wait_s:
  /// how long to wait for channels that have not arrived (default run.timeouts.sample_s).
  void writePendingSteps(std::deque<PendingStep>& pending,
                         std::optional<double> wait_s = std::nullopt);
  /// The same on the failure path, waiting at most 2 s for channels: a failure is logged.
  void writePendingAfterFailure(std::deque<PendingStep>& pending) noexcept;
  /// The step's CouplingReport on railcosim/coupling.
  void publishReport(unsigned n, const core::StepReport& r);
  /// The checkpoint of accepted step n (results synced first).
  void takeCheckpoint(unsigned n, const core::StepReport& r, core::CouplingScheme& scheme);
  /// FINISH to the nodes, their acknowledgement, the closed results and the final run.json.
  void finish();
  /// Waits (10 s at most) until every node reports FINISHED or ABORTED.
  void awaitAcknowledgements();
  /// The abort path: ABORT to the nodes, the final run.json; returns the exit code.
  int abort(const std::exception& e, const std::atomic<bool>& stop);
  /// The last run.json: the final state, or for a restart that failed before the nodes
  /// restored, the continued run's run.json with the attempt added to it.
  void writeFinalRunJson(const std::string& state);

  core::CouplerSettings settings_;
  CouplerRunOptions options_;
  // The state of the run, created by run() in this order.
  Clock::time_point wallStart_;
  std::unique_ptr<RunManifest> manifest_;
  std::unique_ptr<CouplerEndpoints> dds_;
  RunStats stats_;
  std::string abortReason_;
  unsigned acceptSent_ = 0;          ///< steps whose ACCEPT_STEP was sent (ABORT carries it)
  double acceptSentTime_s_ = 0.0;    ///< the end time of the last of them
  std::unique_ptr<RunNodes> nodes_;  ///< once bound
  std::optional<output::ResultsWriter> results_;  ///< its failures end the run
  /// A restart: the checkpoint restored. Until the nodes restored (restartPending_), an
  /// ending run has changed no results: its run.json stays, with the attempt added to it.
  core::CheckpointRecord restored_;
  bool restartPending_ = false;
  std::unique_ptr<CheckpointCoordinator> checkpoints_;
  std::optional<railcosim::core::StateReader>
      restoredScheme_;  ///< at the coupling scheme's records
  std::unique_ptr<ChannelCollector> channels_;
};

}  // namespace railcosim::coupler::dds
