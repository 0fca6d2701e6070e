#include <string>

#include <gtest/gtest.h>

#include "common/config/CaseDocument.hpp"
#include "common/config/ConfigError.hpp"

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

TEST(ConfigNode, ReadsTypedValuesWithinBounds) {
  const auto doc = CaseDocument::fromText("run:\n  dt_s: 0.001\n  n: 3\n  on: true\n", "c.yaml");
  const auto run = doc.root().child("run");
  EXPECT_DOUBLE_EQ(run.getDouble("dt_s", Bounds::positive()), 0.001);
  EXPECT_EQ(run.getInt("n", 1, 10), 3);
  EXPECT_TRUE(run.getBool("on"));
  EXPECT_DOUBLE_EQ(run.getDouble("missing", Bounds::positive(), 7.0), 7.0);
  run.finish();
}

TEST(ConfigNode, OutOfRangeNamesPathLineValueAndAllowedRange) {
  const auto doc = CaseDocument::fromText("run:\n  dt_s: -0.5\n", "c.yaml");
  const auto msg = errorOf([&] { doc.root().child("run").getDouble("dt_s", Bounds::positive()); });
  EXPECT_NE(msg.find("c.yaml:2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("run.dt_s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-0.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;
}

TEST(ConfigNode, WrongTypeIsRejected) {
  const auto doc = CaseDocument::fromText("run:\n  dt_s: fast\n  n: 2.5\n", "c.yaml");
  const auto run = doc.root().child("run");
  EXPECT_NE(errorOf([&] { run.getDouble("dt_s", Bounds::positive()); }).find("'fast'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { run.getInt("n", 0, 9); }).find("an integer"), std::string::npos);
}

TEST(ConfigNode, MissingKeyNamesTheKey) {
  const auto doc = CaseDocument::fromText("run:\n  t_end_s: 1\n", "c.yaml");
  const auto msg = errorOf([&] { doc.root().child("run").getDouble("dt_s", Bounds::positive()); });
  EXPECT_NE(msg.find("missing required key 'dt_s'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("run.dt_s"), std::string::npos) << msg;
}

TEST(ConfigNode, UnknownKeyListsTheAllowedOnes) {
  const auto doc = CaseDocument::fromText("run:\n  dt_s: 1\n  t_edn_s: 2\n", "c.yaml");
  const auto run = doc.root().child("run");
  run.getDouble("dt_s", Bounds::positive());
  run.getDouble("t_end_s", Bounds::positive(), 1.0);
  const auto msg = errorOf([&] { run.finish(); });
  EXPECT_NE(msg.find("unknown key 't_edn_s'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("dt_s, t_end_s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("c.yaml:3:"), std::string::npos) << msg;
}

TEST(ConfigNode, EnumListsAllowedValues) {
  const auto doc = CaseDocument::fromText("coupling:\n  mode: implict\n", "c.yaml");
  const auto msg = errorOf([&] {
    doc.root().child("coupling").getEnum("mode", {"none", "explicit", "implicit"});
  });
  EXPECT_NE(msg.find("'implict' is not allowed; allowed: none, explicit, implicit"),
            std::string::npos)
      << msg;
}

TEST(CaseDocument, DuplicateKeysAreRejectedWithTheirLine) {
  const auto msg =
      errorOf([] { CaseDocument::fromText("run:\n  dt_s: 1\n  dt_s: 2\n", "c.yaml"); });
  EXPECT_NE(msg.find("duplicate key 'dt_s'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("c.yaml:3:"), std::string::npos) << msg;
}

TEST(CaseDocument, NonMappingDocumentsAreRejected) {
  EXPECT_NE(errorOf([] { CaseDocument::fromText("just some words", "c.yaml"); }).find("mapping"),
            std::string::npos);
  EXPECT_NE(
      errorOf([] { CaseDocument::fromText("run: [1, 2\n", "c.yaml"); }).find("not valid YAML"),
      std::string::npos);
  EXPECT_NE(errorOf([] { CaseDocument::fromText("", "c.yaml"); }).find("empty"), std::string::npos);
}

}  // namespace
}  // namespace railcosim::config
