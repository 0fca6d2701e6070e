// dds::Reader's direct handler (docs/decisions.md §9): every sample is offered to it on the
// listener thread first; what it accepts is consumed there, what it declines is queued in
// arrival order for the owner's main thread. One participant writes to itself over DDS on a
// random domain (intraprocess delivery: here the "listener thread" is the writing thread; the
// process tests cover delivery from other processes).
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "Railcosim.h"
#include "common/dds/Inbox.hpp"
#include "common/dds/MessageConversion.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/Writer.hpp"
#include "tests/support/ProcessRunner.hpp"

namespace railcosim::testing {
namespace {

TEST(ReaderDirectHandler, AcceptedSamplesAreConsumedDeclinedOnesQueueInOrder) {
  dds::DdsSettings s;
  s.domainId = randomDomain();
  s.runId = "direct" + std::to_string(s.domainId);
  dds::Participant participant(s, "direct-handler-test");
  dds::Inbox inbox;
  std::mutex m;
  std::vector<std::uint32_t> handled;
  dds::Reader<msg::AeroLoads> reader(participant, "test/direct", dds::TopicKind::Data, inbox,
                                     [&](const msg::AeroLoads& a) {
                                       if (a.header().step() % 2 != 0) return false;
                                       std::lock_guard<std::mutex> lock(m);
                                       handled.push_back(a.header().step());
                                       return true;
                                     });
  dds::Writer<msg::AeroLoads> writer(participant, "test/direct", dds::TopicKind::Data);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (reader.matchedWriters() < 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(reader.matchedWriters(), 1) << "no match within 10 s";

  constexpr std::uint32_t kSamples = 20;
  for (std::uint32_t k = 0; k < kSamples; ++k) {
    msg::AeroLoads a;
    a.header(dds::makeHeader(s.runId, k, 0, 0.001 * k));
    a.bodies().resize(1);
    writer.write(a);
  }
  ASSERT_TRUE(inbox.waitUntil(deadline, [&] { return reader.received() == kSamples; }))
      << "received " << reader.received() << " of " << kSamples;

  std::lock_guard<std::mutex> lock(m);
  ASSERT_EQ(handled.size(), kSamples / 2);
  for (std::uint32_t i = 0; i < handled.size(); ++i) EXPECT_EQ(handled[i], 2 * i);
  const auto queued = reader.takeAll();
  ASSERT_EQ(queued.size(), kSamples / 2);
  for (std::uint32_t i = 0; i < queued.size(); ++i) {
    EXPECT_EQ(queued[i].header().step(), 2 * i + 1);
  }
  EXPECT_EQ(reader.dropped(), 0u);
}

}  // namespace
}  // namespace railcosim::testing
