#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "Railcosim.h"
#include "common/dds/Inbox.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/PeerDirectory.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/TrustedSenders.hpp"
#include "common/dds/Writer.hpp"
#include "coupler_node/core/CouplerSettings.hpp"
#include "coupler_node/core/CouplingTransport.hpp"

namespace railcosim::coupler::dds {

/// The solver nodes of a run, by name and participant, as bound in the start-up handshake.
struct RunNodes {
  std::string fluid;  ///< empty in mode none
  std::string dynamics;
  eprosima::fastrtps::rtps::GuidPrefix_t fluidParticipant;
  eprosima::fastrtps::rtps::GuidPrefix_t dynamicsParticipant;
  std::vector<std::string> all() const;
  std::vector<railcosim::dds::PeerId> ids() const;
};

/// CouplingTransport over the DDS topics of docs/protocol.md. Every wait polls the nodes'
/// status: an ERROR status, a node that ends early or a heartbeat silence longer than the peer
/// timeout throws CouplingError naming the node; so does an answer missing after the sample
/// timeout, or a malformed answer. Answers are read only from the participants of the bound
/// nodes (`trust`, shared with the coupler's other readers; docs/security.md §2).
class DdsCouplingTransport final : public core::CouplingTransport {
 public:
  DdsCouplingTransport(railcosim::dds::Participant& participant, railcosim::dds::Inbox& inbox,
                       railcosim::dds::PeerDirectory& peers, const core::CouplerSettings& settings,
                       railcosim::dds::TrustedSenders& trust);

  /// Binds the run's nodes: from now on only their participants' answers are read (the queues
  /// are purged of everyone else's), and checkNodes() watches exactly them.
  void setNodes(RunNodes nodes);
  /// Called by checkNodes() on a node that claims a role already taken (once per node).
  void setRefusalHandler(
      std::function<void(const railcosim::dds::PeerInfo&, const std::string&)> h) {
    onRefusal_ = std::move(h);
  }
  /// Refuses (once each) every node that claims a role taken by a bound node or by the coupler.
  void refuseIntruders();
  /// Every wait ends with CouplingError once this flag is set (SIGINT/SIGTERM).
  void setStopFlag(const std::atomic<bool>* stop) { stop_ = stop; }
  /// Throws CouplingError if a node of the run failed, ended early or went silent.
  void checkNodes();

  void beginStep(const railcosim::core::StepInfo& step) override;
  void sendKinematics(const railcosim::core::StepInfo& step,
                      const railcosim::core::KinematicsSet& applied) override;
  void sendLoads(const railcosim::core::StepInfo& step,
                 const railcosim::core::LoadSet& applied) override;
  railcosim::core::LoadSet receiveLoads(const railcosim::core::StepInfo& step) override;
  railcosim::core::KinematicsSet receiveKinematics(const railcosim::core::StepInfo& step) override;
  /// Work to do once, the next time the coupler waits for the dynamics' answer (the results row
  /// of the last step, written while the dynamics advances instead of between the steps). It
  /// runs before that wait; what it throws ends the step as the wait would. nullptr: none.
  void runWhileWaitingForDynamics(std::function<void()> task) { whileWaiting_ = std::move(task); }
  void acceptStep(const railcosim::core::StepInfo& step) override;

  /// The initial outputs each solver publishes after configuring (iteration INITIAL_ITERATION).
  railcosim::core::LoadSet receiveInitialLoads();
  railcosim::core::KinematicsSet receiveInitialKinematics();
  void sendInitial(const railcosim::core::KinematicsSet& kinematics,
                   const railcosim::core::LoadSet& loads);
  void sendControl(msg::StepAction action, std::uint32_t step, double time_s,
                   const std::string& reason = {}, std::uint32_t keepFromStep = 0);

 private:
  template <class Msg>
  Msg waitFor(railcosim::dds::Reader<Msg>& reader, std::uint32_t step, std::uint32_t iteration,
              const std::string& node, const char* what);

  railcosim::dds::Participant& participant_;
  railcosim::dds::Inbox& inbox_;
  railcosim::dds::PeerDirectory& peers_;
  const core::CouplerSettings& settings_;
  RunNodes nodes_;
  railcosim::dds::Writer<msg::StepControl> control_;
  railcosim::dds::Writer<msg::BodyKinematics> kinematicsApplied_;
  railcosim::dds::Writer<msg::AeroLoads> loadsApplied_;
  railcosim::dds::Reader<msg::BodyKinematics> kinematicsSolved_;
  railcosim::dds::Reader<msg::AeroLoads> loadsComputed_;
  railcosim::dds::TrustedSenders& trust_;
  std::function<void(const railcosim::dds::PeerInfo&, const std::string&)> onRefusal_;
  std::function<void()> whileWaiting_;
  std::set<std::string> refused_;  ///< node@participant already refused
  double dt_s_ = 0.0;
  const std::atomic<bool>* stop_ = nullptr;
};

}  // namespace railcosim::coupler::dds
