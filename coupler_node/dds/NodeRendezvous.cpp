#include "coupler_node/dds/NodeRendezvous.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>

#include "common/dds/MessageConversion.hpp"
#include "coupler_node/core/CouplingError.hpp"

namespace railcosim::coupler::dds {

using Clock = std::chrono::steady_clock;

NodeRendezvous::NodeRendezvous(const railcosim::dds::Participant& participant,
                               railcosim::dds::PeerDirectory& peers, railcosim::dds::Inbox& inbox,
                               const core::CouplerSettings& settings,
                               const railcosim::dds::DdsSettings& dds)
    : participant_(participant), peers_(peers), inbox_(inbox), settings_(settings), dds_(dds) {}

RunNodes NodeRendezvous::wait(const std::atomic<bool>& stop) {
  RunNodes nodes;
  const auto deadline = Clock::now() + std::chrono::milliseconds(
                                           static_cast<long>(settings_.timeouts.startup_s * 1e3));
  for (;;) {
    if (stop.load()) throw core::CouplingError("interrupted while waiting for the nodes");
    peers_.poll();
    ReadyNodes ready = readyNodes();
    // A role goes to the node first heard of among those READY in it; the others are
    // refused once the nodes are bound (refuseIntruders).
    const auto first = [](const std::vector<railcosim::dds::PeerInfo>& list) {
      return *std::min_element(list.begin(), list.end(), [](const auto& a, const auto& b) {
        return a.firstHeard < b.firstHeard;
      });
    };
    const bool fluidOk = !settings_.needsFluid() || ready.count(msg::ROLE_FLUID);
    if (fluidOk && ready.count(msg::ROLE_DYNAMICS)) {
      if (settings_.needsFluid()) {
        const auto f = first(ready[msg::ROLE_FLUID]);
        nodes.fluid = f.node;
        nodes.fluidParticipant = f.participant;
      }
      const auto d = first(ready[msg::ROLE_DYNAMICS]);
      nodes.dynamics = d.node;
      nodes.dynamicsParticipant = d.participant;
      return nodes;
    }
    if (Clock::now() > deadline) throw core::CouplingError(timeoutMessage(fluidOk));
    inbox_.waitUntil(Clock::now() + std::chrono::milliseconds(100), [] { return false; });
  }
}

NodeRendezvous::ReadyNodes NodeRendezvous::readyNodes() const {
  ReadyNodes ready;
  for (const auto& p : peers_.peers()) {
    if (p.role == msg::ROLE_COUPLER && p.participant != participant_.guidPrefix()) {
      throw core::CouplingError("another coupler '" + p.node + "' (pid " + std::to_string(p.pid) +
                                ") is in run '" + dds_.runId + "': run ids must be unique");
    }
    if (p.role != msg::ROLE_FLUID && p.role != msg::ROLE_DYNAMICS) continue;
    if (p.role == msg::ROLE_FLUID && !settings_.needsFluid()) continue;
    if (p.state == msg::STATE_ERROR) {
      throw core::CaseRejected("node '" + p.node + "' (" + railcosim::dds::toString(p.role) +
                               ") failed to start: " + p.message);
    }
    if (p.state == msg::STATE_READY) ready[p.role].push_back(p);
  }
  return ready;
}

std::string NodeRendezvous::timeoutMessage(bool fluidOk) const {
  std::ostringstream os;
  os << "timed out after " << settings_.timeouts.startup_s << " s waiting for "
     << (settings_.needsFluid() && !fluidOk ? "a fluid node" : "a dynamics node")
     << " to be READY in run '" << dds_.runId << "' (domain " << dds_.domainId << "); nodes seen:";
  for (const auto& p : peers_.peers()) {
    os << " " << p.node << "=" << railcosim::dds::toString(p.state);
  }
  if (peers_.peers().empty()) os << " none";
  return os.str();
}

}  // namespace railcosim::coupler::dds
