#include "coupler_node/dds/DdsCouplingTransport.hpp"

#include <spdlog/spdlog.h>

#include "common/dds/MessageConversion.hpp"
#include "common/dds/SampleError.hpp"
#include "common/dds/TopicNames.hpp"
#include "coupler_node/core/CouplingError.hpp"

namespace railcosim::coupler::dds {

using railcosim::dds::TopicKind;
namespace topic = railcosim::dds::topic;

std::vector<std::string> RunNodes::all() const {
  std::vector<std::string> out;
  if (!fluid.empty()) out.push_back(fluid);
  if (!dynamics.empty()) out.push_back(dynamics);
  return out;
}

std::vector<railcosim::dds::PeerId> RunNodes::ids() const {
  std::vector<railcosim::dds::PeerId> out;
  if (!fluid.empty()) out.push_back({fluid, fluidParticipant});
  if (!dynamics.empty()) out.push_back({dynamics, dynamicsParticipant});
  return out;
}

DdsCouplingTransport::DdsCouplingTransport(railcosim::dds::Participant& participant,
                                           railcosim::dds::Inbox& inbox,
                                           railcosim::dds::PeerDirectory& peers,
                                           const core::CouplerSettings& settings,
                                           railcosim::dds::TrustedSenders& trust)
    : participant_(participant),
      inbox_(inbox),
      peers_(peers),
      settings_(settings),
      control_(participant, topic::kControl, TopicKind::Control),
      kinematicsApplied_(participant, topic::kKinematicsApplied, TopicKind::Data),
      loadsApplied_(participant, topic::kLoadsApplied, TopicKind::Data),
      kinematicsSolved_(
          participant, topic::kKinematicsSolved, TopicKind::Data, inbox, {},
          [&trust](const msg::BodyKinematics&, const railcosim::dds::TrustedSenders::Guid& w) {
            return trust.admits(w);
          }),
      loadsComputed_(
          participant, topic::kLoadsComputed, TopicKind::Data, inbox, {},
          [&trust](const msg::AeroLoads&, const railcosim::dds::TrustedSenders::Guid& w) {
            return trust.admits(w);
          }),
      trust_(trust) {}

void DdsCouplingTransport::setNodes(RunNodes nodes) {
  nodes_ = std::move(nodes);
  std::vector<railcosim::dds::TrustedSenders::Prefix> trusted;
  for (const auto& id : nodes_.ids()) trusted.push_back(id.participant);
  trust_.bind(trusted);
  const auto untrusted = [this](const railcosim::dds::TrustedSenders::Guid& w) {
    return !trust_.admits(w);
  };
  const auto purged =
      kinematicsSolved_.discardFrom(untrusted) + loadsComputed_.discardFrom(untrusted);
  if (purged > 0) spdlog::warn("ignored {} answers from participants of no bound node", purged);
}

void DdsCouplingTransport::refuseIntruders() {
  const auto self = participant_.guidPrefix();
  const auto bound = nodes_.ids();
  for (const auto& p : peers_.peers()) {
    std::string holder;
    if (p.role == msg::ROLE_COUPLER) {
      if (p.participant == self) continue;
      holder = participant_.nodeName() + "' (this coupler";
    } else if (p.role == msg::ROLE_FLUID || p.role == msg::ROLE_DYNAMICS) {
      const std::string& name = p.role == msg::ROLE_FLUID ? nodes_.fluid : nodes_.dynamics;
      if (name.empty()) continue;  // a role this run does not use
      const auto& owner =
          p.role == msg::ROLE_FLUID ? nodes_.fluidParticipant : nodes_.dynamicsParticipant;
      if (p.node == name && p.participant == owner) continue;
      const auto b = peers_.find({name, owner});
      holder = name + "' (pid " + std::to_string(b ? b->pid : 0) + " on " + (b ? b->host : "?");
    } else {
      continue;
    }
    if (!refused_.insert(p.node + "@" + railcosim::dds::participantText(p.participant)).second)
      continue;
    const std::string message =
        "refused node '" + p.node + "' (pid " + std::to_string(p.pid) + " on " + p.host +
        ", participant " + railcosim::dds::participantText(p.participant) + "): the " +
        railcosim::dds::toString(p.role) + " role is taken by '" + holder + ")";
    if (onRefusal_) onRefusal_(p, message);
  }
}

void DdsCouplingTransport::checkNodes() {
  if (stop_ != nullptr && stop_->load()) {
    throw core::CouplingError("interrupted by the user (SIGINT/SIGTERM)");
  }
  peers_.poll();
  refuseIntruders();
  for (const auto& id : nodes_.ids()) {
    const std::string& name = id.node;
    const auto p = peers_.find(id);
    if (!p) continue;
    if (p->state == msg::STATE_ERROR) {
      throw core::CouplingError("node '" + name + "' (" + railcosim::dds::toString(p->role) +
                                ") reported an error: " + p->message);
    }
    if (p->state == msg::STATE_FINISHED || p->state == msg::STATE_ABORTED) {
      throw core::CouplingError("node '" + name + "' (" + railcosim::dds::toString(p->role) +
                                ") ended (" + railcosim::dds::toString(p->state) + ": " +
                                p->message + ") before the run finished");
    }
  }
  const auto timeout =
      std::chrono::milliseconds(static_cast<long>(settings_.timeouts.peer_s * 1000.0));
  for (const auto& p : peers_.lost(nodes_.ids(), timeout)) {
    throw core::CouplingError("lost node '" + p.node + "' (" + railcosim::dds::toString(p.role) +
                              ", pid " + std::to_string(p.pid) + " on " + p.host +
                              "): no heartbeat for " + std::to_string(settings_.timeouts.peer_s) +
                              " s; the process died or its host is unreachable");
  }
}

template <class Msg>
Msg DdsCouplingTransport::waitFor(railcosim::dds::Reader<Msg>& reader, std::uint32_t step,
                                  std::uint32_t iteration, const std::string& node,
                                  const char* what) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(
                                           static_cast<long>(settings_.timeouts.sample_s * 1e3));
  const auto match = [&](const Msg& m) {
    return m.header().step() == step && m.header().iteration() == iteration;
  };
  auto nextCheck = Clock::now() + std::chrono::milliseconds(100);
  for (;;) {
    if (auto m = reader.takeFirst(match)) return *m;
    const auto now = Clock::now();
    if (now >= nextCheck) {
      checkNodes();
      nextCheck = now + std::chrono::milliseconds(100);
    }
    if (now >= deadline) {
      throw core::CouplingError(
          "no " + std::string(what) + " from node '" + node + "' for " +
          (iteration == msg::INITIAL_ITERATION
               ? std::string("its initial state")
               : "step " + std::to_string(step) + ", iteration " + std::to_string(iteration)) +
          " within run.timeouts.sample_s = " + std::to_string(settings_.timeouts.sample_s) + " s");
    }
    inbox_.waitUntil(std::min(deadline, nextCheck), [&] { return reader.any(match); });
  }
}

void DdsCouplingTransport::sendControl(msg::StepAction action, std::uint32_t step, double time_s,
                                       const std::string& reason, std::uint32_t keepFromStep) {
  msg::StepControl c;
  c.header(railcosim::dds::makeHeader(participant_.settings().runId, step, 0, time_s));
  c.dt_s(dt_s_);
  c.action(action);
  c.reason(reason.size() > 1000 ? reason.substr(0, 1000) : reason);
  c.keep_from_step(keepFromStep);
  control_.write(c);
}

void DdsCouplingTransport::beginStep(const railcosim::core::StepInfo& step) {
  dt_s_ = step.dt_s;
  // Answers of earlier steps can no longer be used.
  kinematicsSolved_.discard([&](const msg::BodyKinematics& m) {
    return m.header().iteration() != msg::INITIAL_ITERATION && m.header().step() < step.step;
  });
  loadsComputed_.discard([&](const msg::AeroLoads& m) {
    return m.header().iteration() != msg::INITIAL_ITERATION && m.header().step() < step.step;
  });
  sendControl(msg::BEGIN_STEP, step.step, step.t_s);
}

void DdsCouplingTransport::sendKinematics(const railcosim::core::StepInfo& step,
                                          const railcosim::core::KinematicsSet& applied) {
  kinematicsApplied_.write(railcosim::dds::toMessage(
      applied, railcosim::dds::makeHeader(participant_.settings().runId, step.step, step.iteration,
                                          step.endTime())));
}

void DdsCouplingTransport::sendLoads(const railcosim::core::StepInfo& step,
                                     const railcosim::core::LoadSet& applied) {
  loadsApplied_.write(railcosim::dds::toMessage(
      applied, railcosim::dds::makeHeader(participant_.settings().runId, step.step, step.iteration,
                                          step.endTime())));
}

railcosim::core::LoadSet DdsCouplingTransport::receiveLoads(const railcosim::core::StepInfo& step) {
  const auto m = waitFor(loadsComputed_, step.step, step.iteration, nodes_.fluid, "loads");
  try {
    return railcosim::dds::fromMessage(m, settings_.bodies.size(), topic::kLoadsComputed);
  } catch (const railcosim::dds::SampleError& e) {
    throw core::CouplingError("node '" + nodes_.fluid + "' sent a malformed sample: " + e.what());
  }
}

railcosim::core::KinematicsSet DdsCouplingTransport::receiveKinematics(
    const railcosim::core::StepInfo& step) {
  if (whileWaiting_) {
    const std::function<void()> task = std::move(whileWaiting_);
    whileWaiting_ = nullptr;
    task();
  }
  const auto m =
      waitFor(kinematicsSolved_, step.step, step.iteration, nodes_.dynamics, "kinematics");
  try {
    return railcosim::dds::fromMessage(m, settings_.bodies.size(), topic::kKinematicsSolved);
  } catch (const railcosim::dds::SampleError& e) {
    throw core::CouplingError("node '" + nodes_.dynamics +
                              "' sent a malformed sample: " + e.what());
  }
}

void DdsCouplingTransport::acceptStep(const railcosim::core::StepInfo& step) {
  sendControl(msg::ACCEPT_STEP, step.step, step.endTime());
}

railcosim::core::LoadSet DdsCouplingTransport::receiveInitialLoads() {
  return receiveLoads(railcosim::core::StepInfo{0, msg::INITIAL_ITERATION, 0.0, 0.0});
}

railcosim::core::KinematicsSet DdsCouplingTransport::receiveInitialKinematics() {
  return receiveKinematics(railcosim::core::StepInfo{0, msg::INITIAL_ITERATION, 0.0, 0.0});
}

void DdsCouplingTransport::sendInitial(const railcosim::core::KinematicsSet& kinematics,
                                       const railcosim::core::LoadSet& loads) {
  const auto h =
      railcosim::dds::makeHeader(participant_.settings().runId, 0, msg::INITIAL_ITERATION, 0.0);
  if (!nodes_.fluid.empty()) kinematicsApplied_.write(railcosim::dds::toMessage(kinematics, h));
  loadsApplied_.write(railcosim::dds::toMessage(loads, h));
}

}  // namespace railcosim::coupler::dds
