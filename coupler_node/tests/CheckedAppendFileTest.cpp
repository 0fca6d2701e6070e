// CheckedAppendFile, writeAtomically and SpaceReserve against real write failures: a file-size
// limit (RLIMIT_FSIZE, write() returns EFBIG after a short write) and /dev/full (ENOSPC).
#include "coupler_node/core/CheckedAppendFile.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "coupler_node/core/AtomicFile.hpp"
#include "coupler_node/core/ResultsWriteError.hpp"
#include "coupler_node/core/SpaceReserve.hpp"
#include "tests/support/FileSizeLimit.hpp"
#include "tests/support/ProcessRunner.hpp"

namespace railcosim::coupler::core {
namespace {

namespace fs = std::filesystem;
using testing::FileSizeLimit;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

class CheckedFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::freshDir("checked"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// 37 bytes: 1000 is no multiple of it, so the row that crosses the limit is written in part.
const std::string kRow = "12345,0.25,-1.5e-07,abcdefghijklmnop\n";

TEST_F(CheckedFiles, ARowPastAFileSizeLimitFailsNamingTheFileAndIsCutBack) {
  ASSERT_EQ(kRow.size(), 37u);
  const fs::path path = dir_ / "rows.csv";
  CheckedAppendFile file(path);
  std::string message;
  int written = 0;
  {
    FileSizeLimit limit(1000);
    try {
      for (; written < 100; ++written) file.append(kRow);
    } catch (const ResultsWriteError& e) {
      message = e.what();
      EXPECT_EQ(e.errnum(), EFBIG);
      EXPECT_EQ(e.file(), path);
    }
  }
  ASSERT_FALSE(message.empty()) << "no write failed under a 1000-byte limit";
  EXPECT_EQ(written, 1000 / 37);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find(std::strerror(EFBIG)), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  // Only complete rows are left, and the file ends at a row boundary.
  const std::string content = readAll(path);
  EXPECT_EQ(content.size(), file.size());
  EXPECT_EQ(content.size(), static_cast<std::size_t>(written) * kRow.size());
  std::string expected;
  for (int i = 0; i < written; ++i) expected += kRow;
  EXPECT_EQ(content, expected);
}

TEST_F(CheckedFiles, AfterAFailedRowTheNextRowFollowsTheLastCompleteOne) {
  const fs::path path = dir_ / "rows.csv";
  CheckedAppendFile file(path);
  {
    FileSizeLimit limit(100);
    file.append(kRow);
    file.append(kRow);                                   // 74 bytes
    EXPECT_THROW(file.append(kRow), ResultsWriteError);  // would end at 111
    file.append("short,row\n");                          // 84: fits, after row 2
  }
  file.close();
  EXPECT_EQ(readAll(path), kRow + kRow + "short,row\n");
}

TEST_F(CheckedFiles, NoSpaceOnTheDeviceIsReportedNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  CheckedAppendFile file("/dev/full");
  try {
    file.append(kRow);
    FAIL() << "a write to /dev/full succeeded";
  } catch (const ResultsWriteError& e) {
    EXPECT_EQ(e.errnum(), ENOSPC);
    const std::string message = e.what();
    EXPECT_EQ(message, std::string("cannot write /dev/full: ") + std::strerror(ENOSPC));
  }
}

TEST_F(CheckedFiles, AnAtomicWriteThatFailsLeavesTheOldContentAndNoTemporaryFile) {
  const fs::path target = dir_ / "run.json";
  writeAtomically(target, "{\"status\": \"running\"}\n");
  EXPECT_EQ(readAll(target), "{\"status\": \"running\"}\n");
  {
    FileSizeLimit limit(100);
    try {
      writeAtomically(target, "{\"status\": \"" + std::string(200, 'x') + "\"}\n");
      FAIL() << "a 215-byte write under a 100-byte limit succeeded";
    } catch (const ResultsWriteError& e) {
      EXPECT_EQ(e.file(), target);
      EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(readAll(target), "{\"status\": \"running\"}\n");
  EXPECT_FALSE(fs::exists(dir_ / ".run.json.tmp"));
  writeAtomically(target, "{\"status\": \"finished\"}\n");
  EXPECT_EQ(readAll(target), "{\"status\": \"finished\"}\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(CheckedFiles, ASpaceReserveHoldsItsBytesUntilReleased) {
  const fs::path path = dir_ / ".reserve";
  {
    SpaceReserve reserve(path, 40 * 1024);
    ASSERT_TRUE(fs::exists(path));
    EXPECT_EQ(fs::file_size(path), 40u * 1024u);
    reserve.release();
    EXPECT_FALSE(fs::exists(path));
    reserve.release();  // idempotent
  }
  { SpaceReserve reserve(path, 1024); }
  EXPECT_FALSE(fs::exists(path)) << "the destructor releases the reserve";
}

TEST_F(CheckedFiles, AReserveThatCannotBeMadeFailsNamingItsFile) {
  const fs::path path = dir_ / ".reserve";
  FileSizeLimit limit(4096);
  try {
    SpaceReserve reserve(path, 40 * 1024);
    FAIL() << "a 40 KiB reserve under a 4 KiB limit was made";
  } catch (const ResultsWriteError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_EQ(e.errnum(), EFBIG);
  }
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace railcosim::coupler::core
