// CheckpointStore (docs/restart.md §3): pruning, keepFrom() and the restart's candidates count
// only the files of this case; clear() and removeAfter() delete the files of earlier runs and of
// checkpoints after a restored step.
#include "coupler_node/core/CheckpointStore.hpp"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/ProcessRunner.hpp"

namespace railcosim::coupler::core {
namespace {

namespace fs = std::filesystem;

void put(CheckpointStore& store, std::uint32_t step) {
  CheckpointRecord r;
  r.step = step;
  r.time_s = 0.001 * (step + 1);
  store.write(r, [](railcosim::core::StateWriter& w) { w.put("scheme.x", 1.0); });
}

TEST(CheckpointStore, FilesOfAnotherCaseAreNeitherCountedNorPruned) {
  const fs::path dir = railcosim::testing::freshDir("ckpt-store");
  CheckpointStore other(dir, "bbbbbbbbbbbbbbbb", 2);
  put(other, 399);
  put(other, 499);
  CheckpointStore store(dir, "aaaaaaaaaaaaaaaa", 2);
  put(store, 99);
  // The other case's newer files did not push this one beyond `keep`.
  EXPECT_TRUE(fs::exists(store.path(99)));
  EXPECT_EQ(store.keepFrom(), 99u);
  put(store, 199);
  put(store, 299);
  EXPECT_EQ(store.steps(), (std::vector<std::uint32_t>{299, 199}));
  EXPECT_FALSE(fs::exists(store.path(99)));
  EXPECT_EQ(store.keepFrom(), 199u);
  EXPECT_TRUE(fs::exists(other.path(399)));
  EXPECT_TRUE(fs::exists(other.path(499)));
  EXPECT_EQ(store.allSteps(), (std::vector<std::uint32_t>{499, 399, 299, 199}));
  fs::remove_all(dir);
}

TEST(CheckpointStore, ClearAndRemoveAfterDeleteTheFiles) {
  const fs::path dir = railcosim::testing::freshDir("ckpt-store");
  CheckpointStore store(dir, "aaaaaaaaaaaaaaaa", 3);
  put(store, 99);
  put(store, 199);
  put(store, 299);
  store.removeAfter(199);
  EXPECT_EQ(store.steps(), (std::vector<std::uint32_t>{199, 99}));
  // A run that is not a restart starts without the folder's earlier checkpoints, of any case.
  CheckpointStore other(dir, "bbbbbbbbbbbbbbbb", 3);
  put(other, 599);
  store.clear();
  EXPECT_TRUE(store.allSteps().empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace railcosim::coupler::core
