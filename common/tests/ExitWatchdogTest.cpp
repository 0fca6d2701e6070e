// ExitWatchdog (docs/protocol.md §5): a process whose DDS teardown stalls after its run ended
// exits with the run's status within the bound; one that ends in time is not affected.
#include <chrono>
#include <cstdlib>
#include <thread>

#include <gtest/gtest.h>

#include "common/app/ExitWatchdog.hpp"

namespace railcosim::app {
namespace {

using namespace std::chrono_literals;

/// A stalled teardown: the watchdog is armed, then the process waits far longer than its bound.
[[noreturn]] void stallAfterArming(int status, int secondStatus) {
  ExitWatchdog teardown("stuck-node", 200ms);
  teardown.arm(status);
  if (secondStatus >= 0) teardown.arm(secondStatus);
  std::this_thread::sleep_for(60s);
  std::exit(99);  // the bound did not act
}

TEST(ExitWatchdogDeathTest, StalledTeardownEndsWithTheRunsStatusAndSaysWhy) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(stallAfterArming(3, -1), ::testing::ExitedWithCode(3),
              "stuck-node: error: the process did not end within 0.2 s after its run ended "
              "\\(pid [0-9]+; stalled in the DDS teardown.*exiting with status 3");
}

TEST(ExitWatchdogDeathTest, TheFirstArmedStatusIsTheOneUsed) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(stallAfterArming(0, 5), ::testing::ExitedWithCode(0), "exiting with status 0");
}

TEST(ExitWatchdog, ATeardownThatEndsInTimeCancelsItAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  {
    ExitWatchdog teardown("prompt-node", 30s);
    teardown.arm(4);
    EXPECT_TRUE(teardown.armed());
  }
  // Destroying it cancels the bound without waiting it out (30 s; allow 5 s for a loaded host).
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
  // ... and a cancelled bound never fires: one of 100 ms destroyed at once, then 300 ms waited
  // (had it fired, _exit(4) would have ended this test binary and the test with it).
  { ExitWatchdog(std::string("short-node"), 100ms).arm(4); }
  std::this_thread::sleep_for(300ms);
  SUCCEED();
}

TEST(ExitWatchdog, NeverArmedStartsNoThread) {
  ExitWatchdog teardown("idle-node", 10ms);
  EXPECT_FALSE(teardown.armed());
  std::this_thread::sleep_for(50ms);
}

}  // namespace
}  // namespace railcosim::app
