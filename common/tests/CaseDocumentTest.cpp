#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/config/CaseDocument.hpp"
#include "common/config/CaseOverrides.hpp"
#include "common/config/ConfigError.hpp"

namespace railcosim::config {
namespace {

class CaseFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("railcosim-case-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

TEST_F(CaseFiles, ExtendsDeepMergesTheBase) {
  write("base.yaml", "run:\n  t_end_s: 2\n  dt_s: 0.01\ncoupling:\n  mode: none\n");
  const auto path = write("case.yaml", "extends: base.yaml\nrun:\n  dt_s: 0.001\n");
  const auto doc = CaseDocument::fromFile(path);
  const auto run = doc.root().child("run");
  EXPECT_DOUBLE_EQ(run.getDouble("t_end_s", Bounds::positive()), 2.0);
  EXPECT_DOUBLE_EQ(run.getDouble("dt_s", Bounds::positive()), 0.001);
  EXPECT_EQ(doc.root().child("coupling").getString("mode"), "none");
  EXPECT_FALSE(doc.root().has("extends"));
}

TEST_F(CaseFiles, CircularExtendsIsAnError) {
  write("a.yaml", "extends: b.yaml\n");
  const auto path = write("b.yaml", "extends: a.yaml\n");
  try {
    CaseDocument::fromFile(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("circular"), std::string::npos) << e.what();
  }
}

TEST_F(CaseFiles, MissingBaseIsNamed) {
  const auto path = write("c.yaml", "extends: nowhere.yaml\n");
  try {
    CaseDocument::fromFile(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere.yaml"), std::string::npos) << e.what();
  }
}

TEST(CaseOverrides, SetsNestedValuesAndRejectsUnknownSections) {
  const std::string text = "run:\n  dt_s: 0.01\ncoupling:\n  mode: none\n";
  const auto out = applyOverrides(text, "c.yaml", {"run.dt_s=0.002", "coupling.tolerance=1e-9"});
  const auto doc = CaseDocument::fromText(out, "c.yaml");
  EXPECT_DOUBLE_EQ(doc.root().child("run").getDouble("dt_s", Bounds::positive()), 0.002);
  EXPECT_DOUBLE_EQ(doc.root().child("coupling").getDouble("tolerance", Bounds::positive()), 1e-9);
  EXPECT_THROW(applyOverrides(text, "c.yaml", {"run.dt_s.x=1"}), ConfigError);
  const auto created =
      CaseDocument::fromText(applyOverrides(text, "c.yaml", {"run.timeouts.peer_s=3"}), "c.yaml");
  EXPECT_DOUBLE_EQ(
      created.root().child("run").child("timeouts").getDouble("peer_s", Bounds::positive()), 3.0);
  EXPECT_THROW(applyOverrides(text, "c.yaml", {"run.dt_s"}), ConfigError);
}

}  // namespace
}  // namespace railcosim::config
