#include "coupler_node/dds/CouplerApp.hpp"

#include <algorithm>
#include <csignal>
#include <fstream>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "Railcosim.h"
#include "common/dds/MessageConversion.hpp"
#include "coupler_node/core/AtomicFile.hpp"
#include "coupler_node/core/CouplingError.hpp"
#include "coupler_node/core/CouplingScheme.hpp"
#include "coupler_node/core/ResultsWriteError.hpp"
#include "coupler_node/dds/ChannelCollector.hpp"
#include "coupler_node/dds/CheckpointCoordinator.hpp"
#include "coupler_node/dds/CouplerEndpoints.hpp"
#include "coupler_node/dds/DdsCouplingTransport.hpp"
#include "coupler_node/dds/NodeRendezvous.hpp"
#include "coupler_node/dds/ProgressLine.hpp"
#include "coupler_node/dds/RunManifest.hpp"

namespace railcosim::coupler::dds {
namespace {

double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

/// Whether the nodes declare the same channel columns as the run a restart continues.
bool sameColumns(const std::vector<core::ChannelColumn>& a,
                 const std::vector<core::ChannelColumn>& b) {
  bool same = a.size() == b.size();
  for (std::size_t i = 0; same && i < a.size(); ++i) {
    same = a[i].name == b[i].name && a[i].unit == b[i].unit && a[i].node == b[i].node;
  }
  return same;
}

}  // namespace

CouplerApp::CouplerApp(core::CouplerSettings settings, CouplerRunOptions options)
    : settings_(std::move(settings)), options_(std::move(options)) {}

CouplerApp::~CouplerApp() = default;

int CouplerApp::run(const std::atomic<bool>& stop) {
  wallStart_ = Clock::now();
  // A file-size limit (ulimit -f) then shows as EFBIG from write(), a results write error,
  // instead of killing the coupler with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  manifest_ = std::make_unique<RunManifest>(settings_, options_);
  dds_ = std::make_unique<CouplerEndpoints>(settings_, options_, stop);
  restartPending_ = options_.restart;
  // Checkpoints (docs/restart.md): taken after accepted steps, and on a restart the one to go
  // on from. A restart that cannot start changes nothing in the folder: checked before anything
  // is written.
  checkpoints_ = std::make_unique<CheckpointCoordinator>(dds_->participant, dds_->inbox,
                                                         dds_->trust, settings_, options_.outputDir,
                                                         options_.checkpointTag);
  if (options_.restart && !selectCheckpoint()) return static_cast<int>(CouplerExit::ConfigError);

  try {
    openResults();
    // 1. Publish the case and wait for the solver nodes.
    publishCase();
    bindNodes(stop);
    // 2. Initial state and channel catalogs.
    const InitialState initial = exchangeInitialState();
    declareChannels();
    writeInitialState(initial);
    // 3. The time loop, then FINISH.
    runTimeLoop(stop, initial);
    finish();
  } catch (const std::exception& e) {
    return abort(e, stop);
  }
  return static_cast<int>(CouplerExit::Finished);
}

bool CouplerApp::selectCheckpoint() {
  try {
    const auto readStart = Clock::now();
    restoredScheme_.emplace(checkpoints_->select(options_.fromStep, restored_));
    // The earlier run.json: its restart history goes on.
    std::ifstream previous(options_.outputDir / "run.json");
    manifest_->continueRun(nlohmann::json::parse(previous, nullptr, false), restored_);
    spdlog::info("restart from the checkpoint of step {} (t = {} s), read in {:.6f} s",
                 restored_.step, restored_.time_s, seconds(Clock::now() - readStart));
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return false;
  }
  stats_.accepted = static_cast<unsigned>(restored_.accepted);
  stats_.iterations = static_cast<unsigned long>(restored_.iterations);
  stats_.maxIterations = static_cast<unsigned>(restored_.maxIterations);
  stats_.notConverged = static_cast<unsigned>(restored_.notConverged);
  stats_.lastTime_s = restored_.time_s;
  return true;
}

void CouplerApp::openResults() {
  if (options_.restart) {
    results_.emplace(options_.outputDir, settings_.bodies, restored_.channels, restored_.positions);
  } else {
    results_.emplace(options_.outputDir, settings_.bodies);
    checkpoints_->clear();
  }
  // A restart writes case.yaml and run.json only once the nodes restored (after the cut):
  // until then the folder stays as the run left it.
  if (!options_.restart) {
    results_->writeCase(options_.caseText);
    manifest_->setStatus("starting");
    results_->writeRunJson(manifest_->text());
  }
}

void CouplerApp::publishCase() {
  msg::CaseDescription c;
  c.header(railcosim::dds::makeHeader(options_.dds.runId, 0, msg::INITIAL_ITERATION, 0.0));
  c.schema_version(msg::SCHEMA_VERSION);
  c.case_name(settings_.caseName.size() > 250 ? settings_.caseName.substr(0, 250)
                                              : settings_.caseName);
  c.yaml_text(options_.caseText);
  c.checkpoint_tag(options_.checkpointTag);
  c.restart(options_.restart);
  c.restart_step(restored_.step);
  if (options_.restart) {
    for (const auto& n : restored_.nodes) {
      msg::CheckpointFile f;
      f.node(n.node);
      f.checksum(n.checksum);
      f.size_bytes(n.size_bytes);
      c.checkpoint_files().push_back(f);
    }
    c.header().time_s(restored_.time_s);
  }
  for (const auto& note : settings_.notes) spdlog::info("{}", note);
  dds_->caseWriter.write(c);
  dds_->status.set(msg::STATE_WAITING, "waiting for the solver nodes");
  spdlog::info("run '{}': case {} published, waiting for {} (timeout {} s)", options_.dds.runId,
               settings_.caseName, settings_.needsFluid() ? "fluid and dynamics" : "dynamics",
               settings_.timeouts.startup_s);
}

void CouplerApp::bindNodes(const std::atomic<bool>& stop) {
  nodes_ = std::make_unique<RunNodes>(
      NodeRendezvous(dds_->participant, dds_->peers, dds_->inbox, settings_, options_.dds)
          .wait(stop));
  dds_->transport.setNodes(*nodes_);
  const auto untrusted = [this](const railcosim::dds::TrustedSenders::Guid& w) {
    return !dds_->trust.admits(w);
  };
  dds_->catalogs.discardFrom(untrusted);
  dds_->channels.discardFrom(untrusted);
  dds_->transport.refuseIntruders();
  manifest_->setStatus("running");
  if (!options_.restart) results_->writeRunJson(manifest_->text());
  spdlog::info("nodes ready: fluid '{}', dynamics '{}'",
               nodes_->fluid.empty() ? "-" : nodes_->fluid, nodes_->dynamics);
}

CouplerApp::InitialState CouplerApp::exchangeInitialState() {
  railcosim::core::LoadSet loads(settings_.bodies.size());
  if (settings_.needsFluid()) loads = dds_->transport.receiveInitialLoads();
  spdlog::debug("initial loads received");
  railcosim::core::KinematicsSet kinematics = dds_->transport.receiveInitialKinematics();
  spdlog::debug("initial kinematics received");
  // A restarted node is already past its initial state: nothing is forwarded.
  if (!options_.restart) {
    dds_->transport.sendInitial(settings_.mode == core::CouplingMode::OneWay
                                    ? railcosim::core::KinematicsSet(settings_.bodies.size())
                                    : kinematics,
                                loads);
  }
  return InitialState{std::move(kinematics), std::move(loads)};
}

void CouplerApp::declareChannels() {
  channels_ =
      std::make_unique<ChannelCollector>(dds_->channels, dds_->inbox, dds_->transport, settings_);
  const auto columns = channels_->merge(dds_->catalogs, *nodes_);
  if (options_.restart) {
    if (!sameColumns(columns, results_->channels())) {
      throw core::CaseRejected(
          "--restart: the nodes declare other channels than the run being continued "
          "(restart it with the same node commands)");
    }
  } else {
    results_->setChannels(columns);
  }
  spdlog::debug("channel catalogs: {} columns from {} nodes", columns.size(),
                channels_->catalogsFound());
}

void CouplerApp::writeInitialState(const InitialState& initial) {
  const auto initialChannels = channels_->collect(0, msg::INITIAL_ITERATION);
  if (options_.restart) {
    results_->cutToCheckpoint();  // the nodes have restored: the rows after it are redone
    restartPending_ = false;
    checkpoints_->dropAfter(restored_.step);
    results_->writeCase(options_.caseText);
    results_->writeRunJson(manifest_->text());
  } else {
    results_->writeState(-1, 0.0, 0, true, initial.kinematics, initial.loads, initialChannels);
  }
  spdlog::debug("initial channels received");
}

void CouplerApp::runTimeLoop(const std::atomic<bool>& stop, const InitialState& initial) {
  core::CouplingScheme scheme(settings_, dds_->transport);
  scheme.initialize(initial.kinematics, initial.loads);
  unsigned firstStep = 0;
  if (options_.restart) {
    scheme.restoreState(*restoredScheme_);
    restoredScheme_->finish();
    firstStep = restored_.step + 1;
    restoredScheme_.reset();
  }
  dds_->status.set(msg::STATE_RUNNING, "running");
  const unsigned steps = settings_.steps();
  ProgressLine progress(settings_, options_.progressBar, firstStep, steps);
  // The results row of accepted step n is written in step n + 1, while the coupler waits for
  // the dynamics' first answer: the nodes' channel samples of step n (sent on ACCEPT_STEP n)
  // have arrived by then, and neither that wait nor the writing sits between the steps
  // (docs/performance.md §3). A checkpoint step and the last step are written at once; a
  // failure writes the pending row first.
  std::deque<PendingStep> pending;
  acceptSent_ = stats_.accepted;
  acceptSentTime_s_ = stats_.lastTime_s;
  try {
    for (unsigned n = firstStep; n < steps; ++n) {
      if (stop.load()) throw core::CouplingError("interrupted by the user (SIGINT/SIGTERM)");
      core::StepReport r = scheme.advance(n);
      acceptSent_ = n + 1;  // ACCEPT_STEP n is on the wire: from here on its row must be written
      acceptSentTime_s_ = r.time_s;
      pending.push_back(PendingStep{n, std::move(r)});
      const core::StepReport& report = pending.back().report;
      // Statuses, intruders, lost nodes: once per step (the waits for answers look only when
      // one lasts 100 ms, and the channels no longer make the coupler wait between steps).
      dds_->transport.checkNodes();
      dds_->status.progress(n, report.iterations - 1, report.time_s);
      publishReport(n, report);
      progress.report(n, report);
      if (checkpoints_->due(n, steps)) {
        const PendingStep step = pending.back();
        writePendingSteps(pending);
        takeCheckpoint(step.n, step.report, scheme);
      } else {
        // Rows still pending (no wait for the dynamics wrote them) wait for this step's.
        dds_->transport.runWhileWaitingForDynamics(
            [this, &pending] { writePendingSteps(pending); });
      }
    }
    dds_->transport.runWhileWaitingForDynamics(nullptr);
    writePendingSteps(pending);
  } catch (...) {
    dds_->transport.runWhileWaitingForDynamics(nullptr);
    writePendingAfterFailure(pending);
    throw;
  }
}

void CouplerApp::writePendingSteps(std::deque<PendingStep>& pending, std::optional<double> wait_s) {
  while (!pending.empty()) {
    const PendingStep step = std::move(pending.front());
    pending.pop_front();  // a failed write is not tried again
    const core::StepReport& r = step.report;
    const auto ch = channels_->collect(step.n, 0, wait_s);
    results_->writeState(step.n, r.time_s, r.iterations, r.converged, r.kinematics, r.loads, ch);
    results_->writeIterations(r);
    stats_.add(r);
  }
}

void CouplerApp::writePendingAfterFailure(std::deque<PendingStep>& pending) noexcept {
  if (pending.empty()) return;
  const unsigned first = pending.front().n;
  const unsigned last = pending.back().n;
  try {
    writePendingSteps(pending, 2.0);
  } catch (const std::exception& e) {
    spdlog::error("the results of accepted steps {}..{} are not all written: {}", first, last,
                  e.what());
  }
}

void CouplerApp::publishReport(unsigned n, const core::StepReport& r) {
  msg::CouplingReport rep;
  rep.header(railcosim::dds::makeHeader(options_.dds.runId, n, r.iterations - 1, r.time_s));
  rep.iterations(r.iterations);
  rep.converged(r.converged);
  const core::IterationRecord last = r.records.empty() ? core::IterationRecord{} : r.records.back();
  rep.residual_kinematics_rel(last.kinematics.relative);
  rep.residual_kinematics_abs(last.kinematics.absolute);
  rep.residual_loads_rel(last.loads.relative);
  rep.residual_loads_abs(last.loads.absolute);
  rep.omega(last.omega);
  rep.qn_columns(static_cast<uint32_t>(last.columns));
  rep.wall_step_s(r.wallStep_s);
  rep.wall_fluid_s(r.wallFluid_s);
  rep.wall_dynamics_s(r.wallDynamics_s);
  rep.t_end_s(settings_.t_end_s);
  dds_->reportWriter.write(rep);
}

void CouplerApp::takeCheckpoint(unsigned n, const core::StepReport& r,
                                core::CouplingScheme& scheme) {
  results_->sync();  // the positions the checkpoint records are on the disk
  core::CheckpointRecord rec;
  rec.step = n;
  rec.time_s = r.time_s;
  rec.accepted = stats_.accepted;
  rec.iterations = stats_.iterations;
  rec.maxIterations = stats_.maxIterations;
  rec.notConverged = stats_.notConverged;
  rec.positions = results_->positions();
  rec.channels = results_->channels();
  const auto done =
      checkpoints_->take(rec, dds_->transport, dds_->peers, *nodes_,
                         [&](railcosim::core::StateWriter& w) { scheme.saveState(w); });
  if (!done.is_null()) manifest_->noteCheckpoint(n, r.time_s, done["files"]);
}

void CouplerApp::finish() {
  dds_->transport.sendControl(msg::FINISH, settings_.steps(), settings_.t_end_s);
  dds_->status.set(msg::STATE_FINISHED, "finished");
  awaitAcknowledgements();
  results_->close();
  writeFinalRunJson("finished");
  spdlog::info(
      "finished: {} steps, mean {:.2f} sub-iterations per step, {} not converged, "
      "wall time {:.2f} s; results in {}",
      stats_.accepted, stats_.meanIterations(), stats_.notConverged,
      seconds(Clock::now() - wallStart_), options_.outputDir.string());
}

void CouplerApp::awaitAcknowledgements() {
  // The nodes flush their own outputs on FINISH.
  const auto until = Clock::now() + std::chrono::seconds(10);
  while (Clock::now() < until) {
    dds_->peers.poll();
    bool all = true;
    for (const auto& n : nodes_->ids()) {
      const auto p = dds_->peers.find(n);
      all = all && p && (p->state == msg::STATE_FINISHED || p->state == msg::STATE_ABORTED);
    }
    if (all) break;
    dds_->inbox.waitUntil(Clock::now() + std::chrono::milliseconds(50), [] { return false; });
  }
}

int CouplerApp::abort(const std::exception& e, const std::atomic<bool>& stop) {
  abortReason_ = e.what();
  int exitCode = static_cast<int>(stop.load() ? CouplerExit::Interrupted : CouplerExit::Aborted);
  if (dynamic_cast<const core::CaseRejected*>(&e) != nullptr) {
    exitCode = static_cast<int>(CouplerExit::ConfigError);
  }
  const bool writeFailed = dynamic_cast<const core::ResultsWriteError*>(&e) != nullptr;
  if (writeFailed) {
    exitCode = static_cast<int>(CouplerExit::ResultsWriteFailed);
    manifest_->setError(abortReason_);
  }
  spdlog::error("ABORT: {}", abortReason_);
  try {
    // The steps the nodes were told to accept (their count, docs/protocol.md §4); the
    // results may hold one or two fewer.
    const bool ahead = acceptSent_ > stats_.accepted;
    dds_->transport.sendControl(msg::ABORT, ahead ? acceptSent_ : stats_.accepted,
                                ahead ? acceptSentTime_s_ : stats_.lastTime_s, abortReason_);
    dds_->status.set(msg::STATE_ABORTED, abortReason_);
  } catch (const std::exception& e2) {
    spdlog::warn("could not publish ABORT: {}", e2.what());
  }
  try {
    writeFinalRunJson(writeFailed ? "failed" : "aborted");
  } catch (const std::exception& e3) {
    // Nothing is left to report the state in: the log line must say it.
    spdlog::error("run.json not written: {}", e3.what());
  }
  // Give the ABORT sample time to reach the nodes before the participant goes away.
  dds_->inbox.waitUntil(Clock::now() + std::chrono::milliseconds(300), [] { return false; });
  return exitCode;
}

void CouplerApp::writeFinalRunJson(const std::string& state) {
  if (restartPending_) {
    const nlohmann::json kept = manifest_->failedRestart(restored_.step, abortReason_);
    if (!kept.is_null()) {
      if (results_) {
        results_->writeFinalRunJson(kept.dump(2));
      } else {
        core::writeAtomically(options_.outputDir / "run.json", kept.dump(2) + "\n");
      }
      return;
    }
  }
  manifest_->finish(state, stats_, settings_.steps(), seconds(Clock::now() - wallStart_),
                    abortReason_, dds_->peers.peers());
  if (results_) {
    results_->writeFinalRunJson(manifest_->text());
    return;
  }
  // The results folder could not be set up (no room for the first files or the reserve):
  // still leave a run.json that says why, if the folder exists and takes one small file.
  try {
    std::error_code ec;
    if (std::filesystem::is_directory(options_.outputDir, ec)) {
      core::writeAtomically(options_.outputDir / "run.json", manifest_->text());
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
}

}  // namespace railcosim::coupler::dds
