#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "Railcosim.h"
#include "common/dds/DdsSettings.hpp"
#include "common/dds/Inbox.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/StatusPublisher.hpp"
#include "common/dds/Writer.hpp"
#include "conformance/ChildProcess.hpp"

namespace railcosim::conformance {

/// What the session needs to know about the case and the node.
struct SessionSetup {
  std::string nodeCommand;  ///< without the options run_case.sh appends
  std::string caseName;
  std::string caseText;  ///< the effective YAML (extends merged)
  std::string logFile;
  dds::DdsSettings dds;  ///< domain, transport, run id of this session
  std::size_t bodies = 0;
  std::string checkpointDir;  ///< RAILCOSIM_CHECKPOINT_DIR of the node
  /// A restart session: the node restores the checkpoint of restartStep (docs/restart.md).
  bool restart = false;
  std::uint32_t restartStep = 0;
  std::uint64_t restartChecksum = 0;
};

/// One NodeStatus of the node under test, with its arrival time.
struct StatusSeen {
  std::chrono::steady_clock::time_point at;
  msg::NodeState state = msg::STATE_STARTING;
  std::string message;
  std::uint64_t heartbeat = 0;
};

/// One run with the node under test, the driver playing the coupler (docs/protocol.md): starts
/// the node with `--run-id ID --domain N --transport T --name dynamics`, publishes the case and
/// the coupler's heartbeat, and offers the coupler's side of the protocol step by step. Every
/// wait is bounded and records what the node published meanwhile (status, answers, channels).
class CouplerSession {
 public:
  using Clock = std::chrono::steady_clock;
  explicit CouplerSession(const SessionSetup& setup);
  ~CouplerSession();

  /// Waits for the node's first status; returns the time it took.
  std::optional<double> awaitJoin(std::chrono::milliseconds timeout);
  /// Waits for READY (or ERROR); returns the last state seen.
  msg::NodeState awaitReady(std::chrono::milliseconds timeout);
  /// Waits for the catalog, the initial kinematics and the initial channels; "" if all fine,
  /// else what is missing or wrong.
  std::string checkInitialState(std::chrono::milliseconds timeout);

  void sendInitialLoads();
  void beginStep(std::uint32_t step, double dt);
  void sendLoads(const msg::AeroLoads& loads);
  void acceptStep(std::uint32_t step, double dt);
  /// FINISH after `steps` accepted steps (the step field a node checks, docs/protocol.md §4).
  void finish(std::uint32_t steps, double time_s);
  void abort(const std::string& reason);
  /// CHECKPOINT of accepted step `step`.
  void checkpoint(std::uint32_t step, double time_s, double dt);
  std::optional<msg::CheckpointReport> awaitCheckpoint(std::uint32_t step,
                                                       std::chrono::milliseconds timeout);

  /// Applied loads of (step, iteration) at time_s with a deterministic pattern (variant selects
  /// another pattern).
  msg::AeroLoads makeLoads(std::uint32_t step, std::uint32_t iteration, double time_s,
                           int variant) const;
  /// Waits for the answer to (step, iteration).
  std::optional<msg::BodyKinematics> awaitAnswer(std::uint32_t step, std::uint32_t iteration,
                                                 std::chrono::milliseconds timeout);
  /// Waits for the channels of an accepted step.
  std::optional<msg::ChannelSample> awaitChannels(std::uint32_t step,
                                                  std::chrono::milliseconds timeout);
  /// Waits until the node reports `state`.
  std::optional<StatusSeen> awaitState(msg::NodeState state, std::chrono::milliseconds timeout);
  /// Keeps listening for `duration` (heartbeats, late answers).
  void listen(std::chrono::milliseconds duration);
  std::optional<ChildExit> awaitExit(std::chrono::milliseconds timeout);

  /// Answers received so far per (step, iteration), INITIAL_ITERATION excluded.
  const std::map<std::pair<std::uint32_t, std::uint32_t>, int>& answerCounts() const {
    return answerCounts_;
  }
  const std::vector<StatusSeen>& statusHistory() const { return history_; }
  std::size_t catalogSize() const { return catalogSize_; }
  std::optional<ChildExit> exitIfEnded() { return child_->poll(); }

 private:
  template <class Pred>
  bool pumpUntil(Clock::time_point deadline, Pred pred);
  void pump();
  msg::SampleHeader header(std::uint32_t step, std::uint32_t iteration, double time_s) const;

  SessionSetup setup_;
  std::unique_ptr<dds::Participant> participant_;
  dds::Inbox inbox_;
  std::unique_ptr<dds::StatusPublisher> status_;
  std::unique_ptr<dds::Reader<msg::NodeStatus>> statusReader_;
  std::unique_ptr<dds::Reader<msg::BodyKinematics>> kinematics_;
  std::unique_ptr<dds::Reader<msg::ChannelCatalog>> catalog_;
  std::unique_ptr<dds::Reader<msg::ChannelSample>> channels_;
  std::unique_ptr<dds::Reader<msg::CheckpointReport>> checkpoints_;
  std::unique_ptr<dds::Writer<msg::CaseDescription>> case_;
  std::unique_ptr<dds::Writer<msg::StepControl>> control_;
  std::unique_ptr<dds::Writer<msg::AeroLoads>> loads_;
  std::unique_ptr<ChildProcess> child_;

  std::vector<StatusSeen> history_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> answerCounts_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, msg::BodyKinematics> answers_;
  std::optional<msg::BodyKinematics> initial_;
  std::map<std::uint32_t, msg::ChannelSample> channelSamples_;
  std::optional<msg::ChannelSample> initialChannels_;
  std::size_t catalogSize_ = 0;
  bool catalogSeen_ = false;
};

}  // namespace railcosim::conformance
