#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "Railcosim.h"
#include "common/core/CoupledModel.hpp"
#include "common/dds/Inbox.hpp"
#include "common/dds/NodeExit.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/PeerDirectory.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/RoleTraits.hpp"
#include "common/dds/SolverNodeOptions.hpp"
#include "common/dds/StatusPublisher.hpp"
#include "common/dds/TrustedSenders.hpp"
#include "common/dds/Writer.hpp"

namespace railcosim::dds {

/// The protocol adapter of a fluid or dynamics node (docs/protocol.md §3): joins the run, reads
/// the case, builds the model through the factory, publishes catalog, initial state and READY,
/// then answers every (step, iteration) exactly once from the step's checkpoint, emits channels
/// on ACCEPT_STEP and ends on FINISH or ABORT. Every wait has a timeout; losing the coupler's
/// heartbeat ends the node.
///
/// Trust (docs/security.md §2): the node acts only on control and input samples written by the
/// participant whose case it joined (the coupler), and only on control samples whose step and
/// iteration fit the protocol state; anything else is ignored and logged once per sender.
///
/// Threads: the protocol state and the model are guarded by one mutex (work_). BEGIN_STEP,
/// ACCEPT_STEP and the applied samples are handled either directly on the DDS listener thread
/// that delivers them (AnswerThread::Listener, when the mutex is free and nothing older is
/// queued) or by the main thread from the readers' queues; both paths run the same handlers, so
/// the order of the protocol is the same. The main thread alone supervises (stop signal, coupler
/// heartbeat, idle timeout) and ends the run (FINISH, ABORT, errors).
///
/// Model is core::FluidModel or core::DynamicsModel (the roles of RoleTraits); both are
/// instantiated once, in SolverNode.cpp.
template <class Model>
class SolverNode {
 public:
  using Traits = RoleTraits<Model>;
  using InMsg = typename Traits::InMsg;
  using Factory =
      std::function<std::unique_ptr<Model>(const std::string& caseText, const std::string& name)>;

  SolverNode(SolverNodeOptions options, Factory factory)
      : options_(std::move(options)), factory_(std::move(factory)) {}
  /// Closes the direct path, then releases the readers first: no listener can reach the model,
  /// the writers or work_ once their destruction begins.
  ~SolverNode();
  SolverNode(const SolverNode&) = delete;
  SolverNode& operator=(const SolverNode&) = delete;

  /// Runs the node to the end of the run; returns the process exit code.
  int run(const std::atomic<bool>& stop);

 private:
  using Clock = std::chrono::steady_clock;
  using Output = decltype(std::declval<const Model&>().outputs());
  /// A failure found while handling a sample, ended by the main thread through fail().
  struct Failure {
    NodeExit code;
    std::string message;
  };

  // The steps of run(), in order.
  /// Creates the DDS entities of the node and announces that it waits for the case.
  void join();
  /// Waits for the case (at most the startup timeout) and binds the trust to its writer.
  std::optional<msg::CaseDescription> waitForCase();
  /// The exit code if the run cannot go on with what waitForCase() gave.
  std::optional<int> refuseCase(const std::optional<msg::CaseDescription>& caseMsg);
  /// Builds (and on a restart restores) the model and publishes the initial state and READY;
  /// the exit code if that fails. lock holds work_; it is released before a failure ends the run.
  std::optional<int> configure(const msg::CaseDescription& c, std::unique_lock<std::mutex>& lock);
  void publishInitialState(const std::vector<core::ChannelInfo>& catalog, const Output& initial);
  /// The time loop: supervise, and handle what the direct path left in the queues. The main
  /// thread holds work_ (through lock) except while it waits.
  int supervise(std::unique_lock<std::mutex>& lock);

  // The time loop's parts; they require work_ to be held (through lock where they take one).
  /// Stop signal, a recorded failure, the coupler's heartbeat, the idle timeout: the exit code
  /// once the run must end (lock is then released).
  std::optional<int> checkSupervision(std::unique_lock<std::mutex>& lock);
  /// Handles the next queued sample in protocol order; false if none is queued. end gets the
  /// exit code when the sample ends the run (FINISH, ABORT).
  bool handleNextQueued(std::optional<int>& end);
  /// A control sample taken from the queue; the exit code on FINISH and ABORT.
  std::optional<int> handleQueuedControl(const msg::StepControl& c);
  void dropStaleInputs();
  /// Waits (briefly) for news without holding work_.
  void waitForWork(std::unique_lock<std::mutex>& lock);
  /// Looks the coupler up among the peers once the case named its participant.
  void findCoupler();

  int fail(NodeExit code, const std::string& message);
  bool couplerLost() const;
  /// Ends the run for the model (once): closes the direct path and calls finish(). Holds work_.
  void closeLocked(bool aborted);
  // The handlers below require work_ to be held.
  bool processable(const InMsg& m) const;
  void handleControl(const msg::StepControl& c);
  void handleInput(const InMsg& m);
  void answer(const InMsg& m);
  // Listener-thread entry points (AnswerThread::Listener): true = handled, false = queue it.
  bool directControl(const msg::StepControl& c);
  bool directInput(const InMsg& m);
  bool directAllowed() const;
  /// Gate of the control and input readers (listener thread): the coupler's samples only.
  bool admit(const char* topic, const TrustedSenders::Guid& writer);
  /// Whether a control sample of the coupler fits the protocol state; logs it if not.
  bool consistent(const msg::StepControl& c);
  /// CHECKPOINT: saves the model's state file and reports it on railcosim/checkpoint.
  void writeCheckpoint(const msg::StepControl& c);
  /// Restart: restores the model from its state file of the checkpoint the case names.
  void restoreCheckpointFile(const msg::CaseDescription& c);
  std::filesystem::path checkpointPath(std::uint32_t step) const;

  SolverNodeOptions options_;
  Factory factory_;

  std::unique_ptr<Participant> participant_;
  std::unique_ptr<Inbox> inbox_;
  std::unique_ptr<StatusPublisher> status_;
  std::unique_ptr<PeerDirectory> peers_;
  std::unique_ptr<Reader<msg::CaseDescription>> caseReader_;
  std::unique_ptr<Reader<msg::StepControl>> control_;
  std::unique_ptr<Reader<InMsg>> input_;
  std::unique_ptr<Writer<typename Traits::OutMsg>> output_;
  std::unique_ptr<Writer<msg::ChannelCatalog>> catalog_;
  std::unique_ptr<Writer<msg::ChannelSample>> channels_;
  std::unique_ptr<Writer<msg::CheckpointReport>> checkpointReports_;
  std::unique_ptr<Model> model_;
  std::string checkpointTag_;  ///< the case hash, from the case
  const std::atomic<bool>* stop_ = nullptr;
  TrustedSenders trust_;  ///< the coupler's participant, once the case is read
  std::optional<PeerId> couplerId_;

  // Guarded by work_ once the node is ready (before that only the main thread runs).
  mutable std::mutex work_;
  bool ready_ = false;     ///< READY published: the direct path may run
  bool closed_ = false;    ///< the run has ended for this node: the direct path stays shut
  bool finished_ = false;  ///< model_->finish() has been called
  std::optional<Failure> failure_;
  std::string coupler_;
  eprosima::fastrtps::rtps::GuidPrefix_t couplerParticipant_;
  std::uint32_t nextStep_ = 0;      ///< steps accepted so far = the next BEGIN_STEP
  std::uint64_t inconsistent_ = 0;  ///< control samples of the coupler ignored
  std::size_t bodies_ = 0;
  bool inStep_ = false;
  bool advanced_ = false;
  std::set<std::uint32_t> answered_;
  core::StepInfo step_;
  Clock::time_point lastWork_ = Clock::now();  ///< end of the last handled command or sample
  std::atomic<std::uint64_t> version_{0};      ///< bumped by every handled command or sample
};

extern template class SolverNode<core::FluidModel>;
extern template class SolverNode<core::DynamicsModel>;

}  // namespace railcosim::dds
