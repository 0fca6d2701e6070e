// FolderDigest (openfoam_fluid_node/bridge): the digest of an OpenFOAM checkpoint time folder
// must change with every kind of damage a restart has to refuse (docs/restart.md §7) and be the
// 64-bit FNV-1a of the documented byte sequence (FNV: Fowler, Noll, Vo; IETF draft
// draft-eastlake-fnv, test vector FNV-1a 64 of "a" = 0xaf63dc4c8601ec8c).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "common/core/Checksum.hpp"
#include "openfoam_fluid_node/bridge/FolderDigest.hpp"
#include "tests/support/ProcessRunner.hpp"

namespace fs = std::filesystem;

namespace railcosim::openfoam::bridge {

namespace {

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

class FolderDigestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = railcosim::testing::freshDir("digest") / "0.01";
    write(dir_ / "p", "pressure");
    write(dir_ / "uniform" / "time", "t");
  }
  void TearDown() override { fs::remove_all(dir_.parent_path()); }
  std::uint64_t digest() const { return FolderDigest::of(dir_.string(), false).digest; }
  fs::path dir_;
};

TEST(FolderDigestFnv, ChecksumIsFnv1a64OfTheIetfTestVector) {
  EXPECT_EQ(railcosim::core::checksum64("a"), 0xaf63dc4c8601ec8cull);
}

// The documented sequence: per file in sorted path order its path, a NUL, its bytes, its size
// (8 bytes, little-endian on this machine); then the file count.
TEST_F(FolderDigestTest, IsFnv1aOverPathsContentsAndSizesInSortedOrder) {
  using railcosim::core::checksum64;
  const auto u64 = [](std::uint64_t h, std::uint64_t v) {
    char b[8];
    std::memcpy(b, &v, 8);
    return checksum64(std::string_view(b, 8), h);
  };
  std::uint64_t h = checksum64("");
  h = checksum64(std::string_view("p\0pressure", 10), h);
  h = u64(h, 8);
  h = checksum64(std::string_view("uniform/time\0t", 14), h);
  h = u64(h, 1);
  h = u64(h, 2);
  const FolderDigest d = FolderDigest::of(dir_.string(), true);
  EXPECT_EQ(d.digest, h);
  EXPECT_EQ(d.bytes, 9u);
  EXPECT_EQ(d.files, 2u);
}

TEST_F(FolderDigestTest, ChangesWithTruncationDamageAndMissingExtraOrRenamedFiles) {
  const std::uint64_t clean = digest();
  EXPECT_EQ(digest(), clean);  // reading changes nothing
  write(dir_ / "p", "pressur");
  EXPECT_NE(digest(), clean) << "truncated";
  write(dir_ / "p", "Pressure");
  EXPECT_NE(digest(), clean) << "damaged";
  write(dir_ / "p", "pressure");
  EXPECT_EQ(digest(), clean);
  write(dir_ / "U", "");
  EXPECT_NE(digest(), clean) << "extra (empty) file";
  fs::remove(dir_ / "U");
  fs::rename(dir_ / "p", dir_ / "q");
  EXPECT_NE(digest(), clean) << "renamed";
  fs::remove(dir_ / "q");
  EXPECT_NE(digest(), clean) << "missing";
  EXPECT_THROW(FolderDigest::of((dir_ / "none").string(), false), std::runtime_error);
}

TEST(FolderDigestCombine, DependsOnTheRankOrder) {
  FolderDigest a;
  a.digest = 1;
  a.bytes = 10;
  FolderDigest b;
  b.digest = 2;
  b.bytes = 20;
  const FolderDigest ab = FolderDigest::combine({a, b});
  EXPECT_NE(ab.digest, FolderDigest::combine({b, a}).digest);
  EXPECT_NE(ab.digest, FolderDigest::combine({a}).digest);
  EXPECT_EQ(ab.bytes, 30u);
}

}  // namespace

}  // namespace railcosim::openfoam::bridge
