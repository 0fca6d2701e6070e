// dds::Participant::writerQos: the two writer-local options that halve the context switches per
// coupling step (docs/performance.md §2, §3) are set on every kind of writer, and they take no
// part in QoS matching: a reader with only the QoS a node of your own must use (the table of
// docs/writing-a-node.md, on Fast DDS's defaults otherwise) still matches the writer and gets
// every sample of a lock-step exchange, in order, and the transient-local history when it joins
// late.
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <gtest/gtest.h>

#include "Railcosim.h"
#include "common/dds/Participant.hpp"
#include "common/dds/TopicKind.hpp"
#include "common/dds/TopicNames.hpp"
#include "common/dds/Writer.hpp"
#include "tests/support/ProcessRunner.hpp"

namespace railcosim::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

class WriterQosTest : public ::testing::Test {
 protected:
  WriterQosTest() {
    settings_.domainId = testing::randomDomain();
    settings_.runId = "qos" + std::to_string(settings_.domainId);
    ours_ = std::make_unique<Participant>(settings_, "writer");
    theirs_ = std::make_unique<Participant>(settings_, "their-node");
  }
  ~WriterQosTest() override {
    if (reader_ != nullptr) theirs_->subscriber()->delete_datareader(reader_);
  }

  /// A reader as a node of one's own would make it: Fast DDS's default reader QoS with only the
  /// documented RELIABLE, TRANSIENT_LOCAL, KEEP_ALL set (none of our writer-local options).
  void makePlainReader() {
    fdds::DataReaderQos q = theirs_->subscriber()->get_default_datareader_qos();
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    reader_ = theirs_->subscriber()->create_datareader(
        theirs_->topic<msg::BodyKinematics>(topic::kKinematicsApplied), q);
    ASSERT_NE(reader_, nullptr);
  }

  /// Takes samples until `count` have arrived or 10 s passed; returns their step numbers.
  std::vector<std::uint32_t> takeSteps(std::size_t count) {
    std::vector<std::uint32_t> steps;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    msg::BodyKinematics k;
    fdds::SampleInfo info;
    while (steps.size() < count && std::chrono::steady_clock::now() < deadline) {
      if (reader_->take_next_sample(&k, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) steps.push_back(k.header().step());
      } else {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    }
    return steps;
  }

  static msg::BodyKinematics sample(std::uint32_t step) {
    msg::BodyKinematics k;
    k.header().step(step);
    k.header().iteration(0);
    k.header().time_s(0.001 * (step + 1));
    return k;
  }

  DdsSettings settings_;
  std::unique_ptr<Participant> ours_;
  std::unique_ptr<Participant> theirs_;
  fdds::DataReader* reader_ = nullptr;
};

TEST_F(WriterQosTest, EveryWriterKindSendsNoPiggybackHeartbeatAndSuppressesNacksOnePeriod) {
  for (TopicKind kind : {TopicKind::Case, TopicKind::Durable, TopicKind::Status,
                         TopicKind::Control, TopicKind::Data}) {
    const fdds::DataWriterQos q = ours_->writerQos(kind);
    EXPECT_TRUE(q.reliable_writer_qos().disable_heartbeat_piggyback);
    // 20 ms: a lost packet is repaired within one or two heartbeat periods (docs/distributed.md).
    EXPECT_EQ(q.reliable_writer_qos().times.heartbeatPeriod, eprosima::fastrtps::Duration_t(0, 20000000));
    EXPECT_EQ(q.reliable_writer_qos().times.nackSupressionDuration,
              q.reliable_writer_qos().times.heartbeatPeriod);
    EXPECT_EQ(q.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  }
}

TEST_F(WriterQosTest, APlainReaderMatchesAndGetsALockStepExchangeInOrder) {
  Writer<msg::BodyKinematics> writer(*ours_, topic::kKinematicsApplied, TopicKind::Data);
  makePlainReader();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (writer.matchedReaders() < 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(writer.matchedReaders(), 1) << "a reader without our writer-local options must match";
  // Lock-step as in a coupling step: the next sample only once the previous one arrived, more
  // samples than the writer's keep-last history of 16 holds.
  for (std::uint32_t step = 0; step < 40; ++step) {
    writer.write(sample(step));
    const auto got = takeSteps(1);
    ASSERT_EQ(got.size(), 1u) << "sample of step " << step << " did not arrive within 10 s";
    EXPECT_EQ(got[0], step);
  }
}

TEST_F(WriterQosTest, ALateJoiningPlainReaderGetsTheTransientLocalHistory) {
  Writer<msg::BodyKinematics> writer(*ours_, topic::kKinematicsApplied, TopicKind::Data);
  for (std::uint32_t step = 0; step < 3; ++step) writer.write(sample(step));
  makePlainReader();
  EXPECT_EQ(takeSteps(3), (std::vector<std::uint32_t>{0, 1, 2}));
}

}  // namespace
}  // namespace railcosim::dds
