// Hostile and broken inputs of issue #13: every one must end in a one-line ConfigError, quickly,
// without unbounded memory (the process-level check of every node is tests/fuzz).
#include <sys/stat.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "common/config/BoundedFile.hpp"
#include "common/config/CaseDocument.hpp"
#include "common/config/CaseOverrides.hpp"
#include "common/config/ConfigError.hpp"
#include "common/config/Excerpt.hpp"
#include "common/config/InputLimits.hpp"
#include "common/config/YamlStructureCheck.hpp"

namespace railcosim::config {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

class InputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("railcosim-limits-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

TEST(YamlStructureCheck, SelfReferringAliasIsRefusedWithItsPosition) {
  const std::string e = errorOf([] { CaseDocument::fromText("run: {}\nzz: &r [*r]\n", "c.yaml"); });
  EXPECT_NE(e.find("c.yaml:2:5: YAML anchor"), std::string::npos) << e;
}

TEST(YamlStructureCheck, AliasBombIsRefusedBeforeAnyExpansion) {
  // "Billion laughs": 9 levels of 9 aliases each would expand to 9^9 scalars.
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 9; ++j) text += std::string(j ? ", " : "") + "*a" + std::to_string(i - 1);
    text += "]\n";
  }
  const std::string e = errorOf([&] { YamlStructureCheck::run(text, "bomb.yaml"); });
  EXPECT_NE(e.find("bomb.yaml:1:5: YAML anchor"), std::string::npos) << e;
}

TEST(YamlStructureCheck, ASecondDocumentIsAnError) {
  const std::string e = errorOf([] { CaseDocument::fromText("run: {}\n---\nrun: {}\n", "two"); });
  EXPECT_NE(e.find("two:2:1: a second YAML document"), std::string::npos) << e;
}

TEST(YamlStructureCheck, NestingIsCappedAt32Levels) {
  const std::string ok = "a: " + std::string(31, '[') + std::string(31, ']') + "\n";
  EXPECT_NO_THROW(YamlStructureCheck::run(ok, "ok"));  // the mapping + 31 lists = 32 levels
  const std::string deep = "a: " + std::string(10000, '[') + "\n";
  const std::string e = errorOf([&] { YamlStructureCheck::run(deep, "deep"); });
  EXPECT_NE(e.find("nested deeper than 32 levels"), std::string::npos) << e;
}

TEST(YamlStructureCheck, TagsAndNulBytesAreRefused) {
  EXPECT_NE(errorOf([] { YamlStructureCheck::run("a: !!binary aGVsbG8=\n", "t"); }).find("tag"),
            std::string::npos);
  EXPECT_NE(errorOf([] { YamlStructureCheck::run(std::string("a: 1\0", 5), "n"); }).find("NUL"),
            std::string::npos);
  EXPECT_NO_THROW(YamlStructureCheck::run("a: 'quoted'\nb: \"double\"\nc: plain\n", "q"));
}

TEST(YamlStructureCheck, CaseTextLargerThanTheCapIsRefused) {
  const std::string big(InputLimits::kMaxCaseBytes + 1, ' ');
  EXPECT_NE(errorOf([&] { YamlStructureCheck::run(big, "big"); }).find("at most 1048576"),
            std::string::npos);
}

TEST_F(InputFiles, DevicesDirectoriesAndPipesAreRefusedWithoutReading) {
  EXPECT_NE(errorOf([] {
              BoundedFile::read("/dev/zero", 100, "case file");
            }).find("'/dev/zero': the case file is a character device; allowed: a regular file"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              BoundedFile::read(dir_.string(), 100, "vehicle file");
            }).find("is a directory"),
            std::string::npos);
  const std::string fifo = (dir_ / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A FIFO with no writer: opening must not block, and it is refused.
  EXPECT_NE(errorOf([&] { BoundedFile::read(fifo, 100, "case file"); }).find("named pipe"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              BoundedFile::read((dir_ / "missing").string(), 100, "case file");
            }).find("No such file or directory"),
            std::string::npos);
}

TEST_F(InputFiles, SizeCapIsEnforced) {
  const std::string path = write("big.yaml", std::string(101, 'x'));
  EXPECT_EQ(BoundedFile::read(path, 101, "case file").size(), 101u);
  EXPECT_NE(errorOf([&] {
              BoundedFile::read(path, 100, "case file");
            }).find("has 101 bytes; allowed: at most 100"),
            std::string::npos);
}

TEST_F(InputFiles, ExtendsOfDevZeroNamesTheReferenceAndTheDevice) {
  const std::string path = write("case.yaml", "extends: /dev/zero\nrun: {}\n");
  const std::string e = errorOf([&] { CaseDocument::fromFile(path); });
  EXPECT_NE(e.find("case.yaml:1:10: extends: '/dev/zero': the case file is a character device"),
            std::string::npos)
      << e;
}

TEST_F(InputFiles, AThousandEntryExtendsListIsRefusedAtOnce) {
  write("base.yaml", "run: {t_end_s: 1, dt_s: 0.1}\n");
  std::string list = "extends: [";
  for (int i = 0; i < 1000; ++i) list += std::string(i ? ", " : "") + "base.yaml";
  const std::string path = write("case.yaml", list + "]\n");
  const std::string e = errorOf([&] { CaseDocument::fromFile(path); });
  EXPECT_NE(e.find("extends: 1000 base files in the chain; allowed: at most 16"), std::string::npos)
      << e;
}

TEST_F(InputFiles, ExtendsChainsDeeperThanEightAreRefused) {
  write("f0.yaml", "run: {t_end_s: 1, dt_s: 0.1}\n");
  for (int i = 1; i <= 9; ++i) {
    write("f" + std::to_string(i) + ".yaml", "extends: f" + std::to_string(i - 1) + ".yaml\n");
  }
  EXPECT_NO_THROW(CaseDocument::fromFile((dir_ / "f7.yaml").string()));  // 8 files
  const std::string e = errorOf([&] { CaseDocument::fromFile((dir_ / "f9.yaml").string()); });
  EXPECT_NE(e.find("chain deeper than 8 files"), std::string::npos) << e;
}

TEST(Excerpt, LongValuesAreCutAndControlCharactersEscaped) {
  const std::string huge(200000, 'a');
  const std::string q = quoted(huge);
  EXPECT_LT(q.size(), 100u);
  EXPECT_NE(q.find("(200000 characters)"), std::string::npos);
  EXPECT_EQ(quoted("a\nb"), "'a\\nb'");
  const ConfigError e("first line\nsecond line " + huge);
  const std::string m = e.what();
  EXPECT_EQ(m.find('\n'), std::string::npos);
  EXPECT_LE(m.size(), InputLimits::kMaxMessageChars + 10);
}

TEST(Excerpt, AHugeValueInACaseGivesAShortOneLineError) {
  const std::string text = "run:\n  dt_s: \"" + std::string(200000, '9') + "x\"\n";
  const std::string e = errorOf([&] {
    CaseDocument::fromText(text, "c.yaml")
        .root()
        .child("run")
        .getDouble("dt_s", Bounds::positive());
  });
  EXPECT_NE(e.find("c.yaml:2:9: run.dt_s"), std::string::npos) << e.substr(0, 200);
  EXPECT_LT(e.size(), 300u);
}

TEST(CaseDocument, NonScalarKeysAreRefused) {
  const std::string e = errorOf([] { CaseDocument::fromText("run:\n  ? [a, b]\n  : 1\n", "k"); });
  EXPECT_NE(e.find("a key must be a plain, non-empty name"), std::string::npos) << e;
}

}  // namespace
}  // namespace railcosim::config

namespace railcosim::config {
namespace {

TEST(CaseOverridesLimits, AnAliasInASetValueIsRefused) {
  std::string e;
  try {
    applyOverrides("run: {dt_s: 1}\n", "c.yaml", {"run.dt_s=&r [*r]"});
  } catch (const ConfigError& ex) {
    e = ex.what();
  }
  EXPECT_NE(e.find("--set 'run.dt_s=&r [*r]':1:1: YAML anchor"), std::string::npos) << e;
}

}  // namespace
}  // namespace railcosim::config

namespace railcosim::config {
namespace {

// yaml-cpp looks mapping keys up linearly, so merging or reading a mapping of n keys costs n^2:
// 30 000 entries under `nodes:` took minutes before the cap (review of issue #13).
TEST(YamlStructureCheck, MappingsOfMoreThanAThousandKeysAreRefusedAtOnce) {
  std::string ok = "nodes:\n";
  for (int i = 0; i < 1000; ++i) ok += "  n" + std::to_string(i) + ": {}\n";
  EXPECT_NO_THROW(YamlStructureCheck::run(ok, "ok"));
  std::string big = ok;
  for (int i = 1000; i < 30000; ++i) big += "  n" + std::to_string(i) + ": {}\n";
  std::string e;
  try {
    YamlStructureCheck::run(big, "big.yaml");
  } catch (const ConfigError& ex) {
    e = ex.what();
  }
  EXPECT_NE(e.find("big.yaml:1002:3: more than 1000 keys in one mapping"), std::string::npos) << e;
  // Long lists stay allowed (probe lists, profile points).
  std::string list = "a: [";
  for (int i = 0; i < 5000; ++i) list += std::string(i ? ", " : "") + "1";
  EXPECT_NO_THROW(YamlStructureCheck::run(list + "]\n", "list"));
}

}  // namespace
}  // namespace railcosim::config
