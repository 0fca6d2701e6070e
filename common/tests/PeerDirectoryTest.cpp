// dds::PeerDirectory: what it records of the status samples on railcosim/status (the last one
// of each (node, participant), every field), when poll() says something changed (a new peer or
// a new state, not a plain heartbeat), how two participants claiming one name stay apart, and
// that it forgets no one: a silent node stays listed and lost() reports it unless it ended.
// Participants of this process write to each other over DDS on a random domain (intraprocess
// delivery); the process tests cover peers in other processes.
#include "common/dds/PeerDirectory.hpp"

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/dds/Inbox.hpp"
#include "common/dds/MessageConversion.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/TopicNames.hpp"
#include "common/dds/Writer.hpp"
#include "tests/support/ProcessRunner.hpp"

namespace railcosim::dds {
namespace {

using dds::PeerDirectory;
using dds::PeerId;
using dds::PeerInfo;

class PeerDirectoryTest : public ::testing::Test {
 protected:
  PeerDirectoryTest() {
    settings_.domainId = testing::randomDomain();
    settings_.runId = "peers" + std::to_string(settings_.domainId);
    a_ = std::make_unique<dds::Participant>(settings_, "peer-a");
    b_ = std::make_unique<dds::Participant>(settings_, "peer-b");
    own_ = std::make_unique<dds::Participant>(settings_, "directory");
    directory_ = std::make_unique<PeerDirectory>(*own_, inbox_);
  }

  /// A status writer of one node name (the status QoS keeps one instance per writer).
  static std::unique_ptr<dds::Writer<msg::NodeStatus>> writerOn(dds::Participant& p) {
    return std::make_unique<dds::Writer<msg::NodeStatus>>(p, dds::topic::kStatus,
                                                          dds::TopicKind::Status);
  }

  static msg::NodeStatus status(const std::string& node, msg::NodeRole role, msg::NodeState state,
                                std::uint64_t heartbeat) {
    msg::NodeStatus s;
    s.node(node);
    s.role(role);
    s.state(state);
    s.heartbeat(heartbeat);
    return s;
  }

  /// Polls until pred() holds (at most 10 s); `changed` collects what poll() returned.
  template <class Pred>
  bool pollUntil(Pred pred, bool* changed = nullptr) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    return inbox_.waitUntil(deadline, [&] {
      const bool c = directory_->poll();
      if (changed != nullptr) *changed = *changed || c;
      return pred();
    });
  }

  std::optional<PeerInfo> find(const std::string& node, const dds::Participant& p) const {
    return directory_->find(PeerId{node, p.guidPrefix()});
  }

  dds::DdsSettings settings_;
  dds::Inbox inbox_;
  std::unique_ptr<dds::Participant> a_, b_, own_;
  std::unique_ptr<PeerDirectory> directory_;
};

TEST_F(PeerDirectoryTest, RecordsEveryFieldOfTheLastStatusAndReportsNewPeersAndStates) {
  EXPECT_FALSE(directory_->poll());
  EXPECT_TRUE(directory_->peers().empty());
  const auto w = writerOn(*a_);
  msg::NodeStatus s = status("fluid", msg::ROLE_FLUID, msg::STATE_STARTING, 1);
  s.header(dds::makeHeader(settings_.runId, 12, 3, 0.25));
  s.message(std::string("meshing"));
  s.wall_time_s(1.5);
  s.host(std::string("host-a"));
  s.pid(4242);
  w->write(s);
  bool changed = false;
  ASSERT_TRUE(pollUntil([&] { return find("fluid", *a_).has_value(); }, &changed));
  EXPECT_TRUE(changed) << "a new peer is a change";
  PeerInfo p = *find("fluid", *a_);
  EXPECT_EQ(p.node, "fluid");
  EXPECT_EQ(p.participant, a_->guidPrefix());
  EXPECT_EQ(p.role, msg::ROLE_FLUID);
  EXPECT_EQ(p.state, msg::STATE_STARTING);
  EXPECT_EQ(p.message, "meshing");
  EXPECT_EQ(p.heartbeat, 1u);
  EXPECT_EQ(p.host, "host-a");
  EXPECT_EQ(p.pid, 4242);
  EXPECT_EQ(p.step, 12u);
  EXPECT_EQ(p.iteration, 3u);
  EXPECT_EQ(p.time_s, 0.25);
  EXPECT_EQ(p.wall_time_s, 1.5);
  EXPECT_EQ(p.firstHeard, 1u);

  // A heartbeat in the same state updates the entry but is no change.
  s.heartbeat(2);
  s.message(std::string("still meshing"));
  w->write(s);
  changed = false;
  ASSERT_TRUE(pollUntil([&] { return find("fluid", *a_)->heartbeat == 2u; }, &changed));
  EXPECT_FALSE(changed);
  EXPECT_EQ(find("fluid", *a_)->message, "still meshing");

  s.heartbeat(3);
  s.state(msg::STATE_READY);
  w->write(s);
  changed = false;
  ASSERT_TRUE(pollUntil([&] { return find("fluid", *a_)->state == msg::STATE_READY; }, &changed));
  EXPECT_TRUE(changed) << "a new state is a change";
  EXPECT_EQ(directory_->peers().size(), 1u);
  EXPECT_EQ(find("fluid", *a_)->firstHeard, 1u) << "the order of first hearing is kept";
}

TEST_F(PeerDirectoryTest, TwoParticipantsClaimingOneNameAreTwoPeers) {
  const auto wa = writerOn(*a_);
  const auto wb = writerOn(*b_);
  wa->write(status("dynamics", msg::ROLE_DYNAMICS, msg::STATE_WAITING, 1));
  ASSERT_TRUE(pollUntil([&] { return find("dynamics", *a_).has_value(); }));
  wb->write(status("dynamics", msg::ROLE_DYNAMICS, msg::STATE_READY, 7));
  ASSERT_TRUE(pollUntil([&] { return find("dynamics", *b_).has_value(); }));
  EXPECT_EQ(directory_->peers().size(), 2u);
  EXPECT_EQ(find("dynamics", *a_)->state, msg::STATE_WAITING);
  EXPECT_EQ(find("dynamics", *b_)->state, msg::STATE_READY);
  EXPECT_EQ(find("dynamics", *b_)->heartbeat, 7u);
  EXPECT_FALSE(find("dynamics", *own_).has_value()) << "a name is bound to its participant";
  EXPECT_FALSE(directory_->find(PeerId{"fluid", a_->guidPrefix()}).has_value());

  // A second node name of participant a: ofParticipant still gives the one heard of first.
  const auto wa2 = writerOn(*a_);
  wa2->write(status("fluid", msg::ROLE_FLUID, msg::STATE_READY, 1));
  ASSERT_TRUE(pollUntil([&] { return find("fluid", *a_).has_value(); }));
  EXPECT_EQ(directory_->ofParticipant(a_->guidPrefix())->node, "dynamics");
  EXPECT_EQ(directory_->ofParticipant(b_->guidPrefix())->node, "dynamics");
  EXPECT_FALSE(directory_->ofParticipant(own_->guidPrefix()).has_value());
  EXPECT_EQ(directory_->byRole(msg::ROLE_DYNAMICS).size(), 2u);
  ASSERT_EQ(directory_->byRole(msg::ROLE_FLUID).size(), 1u);
  EXPECT_TRUE(directory_->byRole(msg::ROLE_COUPLER).empty());
}

TEST_F(PeerDirectoryTest, ByRoleListsNodesInNameOrder) {
  const auto wz = writerOn(*a_);
  const auto wm = writerOn(*a_);
  wz->write(status("zeta", msg::ROLE_FLUID, msg::STATE_READY, 1));
  wm->write(status("alpha", msg::ROLE_FLUID, msg::STATE_READY, 1));
  ASSERT_TRUE(pollUntil([&] { return directory_->peers().size() == 2u; }));
  const auto fluids = directory_->byRole(msg::ROLE_FLUID);
  ASSERT_EQ(fluids.size(), 2u);
  EXPECT_EQ(fluids[0].node, "alpha");
  EXPECT_EQ(fluids[1].node, "zeta");
}

TEST_F(PeerDirectoryTest, ASilentNodeStaysListedAndIsLostUnlessItEnded) {
  const auto running = writerOn(*a_);
  const auto finished = writerOn(*a_);
  const auto aborted = writerOn(*b_);
  running->write(status("fluid", msg::ROLE_FLUID, msg::STATE_RUNNING, 1));
  finished->write(status("dynamics", msg::ROLE_DYNAMICS, msg::STATE_FINISHED, 1));
  aborted->write(status("dynamics", msg::ROLE_DYNAMICS, msg::STATE_ABORTED, 1));
  ASSERT_TRUE(pollUntil([&] { return directory_->peers().size() == 3u; }));
  const std::vector<PeerId> nodes = {
      PeerId{"fluid", a_->guidPrefix()}, PeerId{"dynamics", a_->guidPrefix()},
      PeerId{"dynamics", b_->guidPrefix()}, PeerId{"never-heard", a_->guidPrefix()}};
  EXPECT_TRUE(directory_->lost(nodes, std::chrono::hours(1)).empty());
  // 50 ms of silence against a 10 ms timeout: the running node is lost; the ended ones and the
  // one never heard of are not.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  directory_->poll();
  const auto lost = directory_->lost(nodes, std::chrono::milliseconds(10));
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].node, "fluid");
  EXPECT_EQ(lost[0].participant, a_->guidPrefix());
  EXPECT_EQ(directory_->peers().size(), 3u) << "the directory forgets no one";
}

TEST(PeerDirectoryText, RolesAndStatesHaveTheirMessageNames) {
  EXPECT_EQ(dds::toString(msg::ROLE_COUPLER), "coupler");
  EXPECT_EQ(dds::toString(msg::ROLE_FLUID), "fluid");
  EXPECT_EQ(dds::toString(msg::ROLE_DYNAMICS), "dynamics");
  EXPECT_EQ(dds::toString(msg::ROLE_MONITOR), "monitor");
  EXPECT_EQ(dds::toString(msg::STATE_STARTING), "STARTING");
  EXPECT_EQ(dds::toString(msg::STATE_READY), "READY");
  EXPECT_EQ(dds::toString(msg::STATE_FINISHED), "FINISHED");
  EXPECT_EQ(dds::toString(msg::STATE_ABORTED), "ABORTED");
  EXPECT_EQ(dds::toString(msg::STATE_ERROR), "ERROR");
}

}  // namespace
}  // namespace railcosim::dds
