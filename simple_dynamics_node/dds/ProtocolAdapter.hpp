#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "Railcosim.h"
#include "RailcosimPubSubTypes.h"
#include "dds/AdapterOptions.hpp"
#include "dds/ExitCode.hpp"
#include "dds/NodeParticipant.hpp"
#include "dds/SampleReader.hpp"
#include "dds/SampleWriter.hpp"
#include "dds/StatusHeartbeat.hpp"
#include "dds/Wakeup.hpp"
#include "model/SimpleTrainModel.hpp"

namespace simple_dynamics::dds {

/// The dynamics role of docs/protocol.md, written against that page and the generated IDL types
/// only: waits for the case, configures the SimpleTrainModel from it, publishes catalog, initial
/// kinematics, initial channels and READY; then per step checkpoints on BEGIN_STEP, answers
/// every applied-loads sample (n, k) exactly once from the checkpoint, emits channels on
/// ACCEPT_STEP, and ends on FINISH (0) or ABORT (3). Malformed samples are answered with an
/// ERROR status, never with kinematics (exit 6). Every wait is bounded.
class ProtocolAdapter {
 public:
  explicit ProtocolAdapter(AdapterOptions options);
  ~ProtocolAdapter();
  /// Runs to the end of the run; returns the process exit code.
  int run(const std::atomic<bool>& stop);

 private:
  using Clock = std::chrono::steady_clock;
  using LoadsReader = SampleReader<railcosim::msg::AeroLoads, railcosim::msg::AeroLoadsPubSubType>;

  // The steps of run(), in order.
  /// Creates the DDS entities and announces that the node waits for the case.
  void join();
  /// Waits for the case (at most the startup timeout); couplerParticipant gets its writer.
  std::optional<railcosim::msg::CaseDescription> waitForCase(std::string& couplerParticipant);
  /// The exit code if the run cannot go on with what waitForCase() gave.
  std::optional<int> refuseCase(const std::optional<railcosim::msg::CaseDescription>& caseMsg);
  /// Trusts the case's writer only, builds (and on a restart restores) the model, publishes the
  /// initial state and READY; the exit code if that fails.
  std::optional<int> configure(const railcosim::msg::CaseDescription& c,
                               const std::string& couplerParticipant);
  void publishInitialState();
  /// The time loop: supervision, the queued samples, the bounded wait.
  int supervise();

  // The time loop's parts.
  /// Stop signal, the coupler's heartbeat, the idle timeout: the exit code once the run ends.
  std::optional<int> checkSupervision(Clock::time_point idleDeadline);
  /// Handles the queued control samples and one applied-loads sample; worked = something was
  /// taken. The exit code when the run ends.
  std::optional<int> handleQueued(bool& worked);
  void dropStaleLoads();

  int fail(ExitCode code, railcosim::msg::NodeState state, const std::string& message);
  /// Handles one control sample; returns an exit code when the run ends.
  std::optional<int> handleControl(const railcosim::msg::StepControl& c);
  /// Answers one applied-loads sample; throws std::invalid_argument (rejected sample).
  void handleLoads(const railcosim::msg::AeroLoads& m);
  std::vector<model::BodyLoad> checkedLoads(const railcosim::msg::AeroLoads& m,
                                            const std::string& where) const;
  void publishKinematics(std::uint32_t step, std::uint32_t iteration, double time_s);
  void publishChannels(std::uint32_t step, std::uint32_t iteration, double time_s);
  /// CHECKPOINT: writes the model's state file and reports it on railcosim/checkpoint.
  void writeCheckpoint(const railcosim::msg::StepControl& c);
  /// Restart: the state file of the case's checkpoint; throws std::runtime_error.
  void restoreCheckpoint(const railcosim::msg::CaseDescription& c);
  std::filesystem::path checkpointPath(std::uint32_t step) const;
  void pollStatus();
  bool couplerLost() const;

  AdapterOptions options_;
  Wakeup wakeup_;
  std::unique_ptr<NodeParticipant> participant_;
  std::unique_ptr<StatusHeartbeat> status_;
  std::unique_ptr<SampleReader<railcosim::msg::NodeStatus, railcosim::msg::NodeStatusPubSubType>>
      statusReader_;
  std::unique_ptr<
      SampleReader<railcosim::msg::CaseDescription, railcosim::msg::CaseDescriptionPubSubType>>
      caseReader_;
  std::unique_ptr<SampleReader<railcosim::msg::StepControl, railcosim::msg::StepControlPubSubType>>
      control_;
  std::unique_ptr<LoadsReader> loads_;
  std::unique_ptr<
      SampleWriter<railcosim::msg::BodyKinematics, railcosim::msg::BodyKinematicsPubSubType>>
      kinematics_;
  std::unique_ptr<
      SampleWriter<railcosim::msg::ChannelCatalog, railcosim::msg::ChannelCatalogPubSubType>>
      catalog_;
  std::unique_ptr<
      SampleWriter<railcosim::msg::ChannelSample, railcosim::msg::ChannelSamplePubSubType>>
      channels_;
  std::unique_ptr<
      SampleWriter<railcosim::msg::CheckpointReport, railcosim::msg::CheckpointReportPubSubType>>
      checkpoints_;
  std::unique_ptr<model::SimpleTrainModel> model_;
  const std::atomic<bool>* stop_ = nullptr;

  std::string coupler_;
  Clock::time_point couplerSeen_;
  bool couplerDone_ = false;
  bool inStep_ = false;
  bool advanced_ = false;
  std::uint32_t step_ = 0;
  double stepStart_s_ = 0.0;
  double dt_s_ = 0.0;
  std::set<std::uint32_t> answered_;
};

}  // namespace simple_dynamics::dds
