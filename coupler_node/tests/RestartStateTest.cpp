// Checkpoint state files and the coupler's restart (issue #15, docs/restart.md), in process:
// records read back bit for bit; truncated, damaged, foreign or mismatched files refused with one
// line; the coupling scheme and the verification models restored from a checkpoint continue
// bit-identically with IQN-ILS (serial and parallel), i.e. the reuse window is restored.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/config/CaseDocument.hpp"
#include "common/config/CaseFingerprint.hpp"
#include "common/config/CaseOverrides.hpp"
#include "common/core/CheckpointError.hpp"
#include "common/core/StateFile.hpp"
#include "coupler_node/config/CouplerConfigReader.hpp"
#include "coupler_node/core/CouplingScheme.hpp"
#include "examples/verification/AddedMassFluidModel.hpp"
#include "examples/verification/StructureModel.hpp"
#include "examples/verification/VerificationConfigReader.hpp"
#include "tests/support/InProcessTransport.hpp"

namespace railcosim::coupler::core {
namespace {

namespace fs = std::filesystem;

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

railcosim::core::StateWriter sample() {
  railcosim::core::StateWriter w("tag-a", 41);
  w.put("x", -0.0);
  w.putInteger("n", -7);
  w.put("v", std::vector<double>{1.0 / 3.0, std::numeric_limits<double>::denorm_min(), 1e308});
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6.5;
  w.put("m", m);
  w.putText("t", "a name");
  return w;
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const railcosim::core::CheckpointError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StateFile, RecordsReadBackBitForBit) {
  railcosim::core::StateReader r(sample().bytes(), "mem", "tag-a", 41);
  EXPECT_EQ(bits(r.number("x")), bits(-0.0));
  EXPECT_EQ(r.integer("n"), -7);
  const auto v = r.numbers("v", 3);
  EXPECT_EQ(bits(v[0]), bits(1.0 / 3.0));
  EXPECT_EQ(bits(v[1]), bits(std::numeric_limits<double>::denorm_min()));
  EXPECT_EQ(r.matrix("m", 2, 3)(1, 2), 6.5);
  EXPECT_EQ(r.text("t"), "a name");
  r.finish();
}

TEST(StateFile, DamagedForeignAndMismatchedFilesAreRefusedWithOneLine) {
  const std::string good = sample().bytes();
  for (std::size_t cut : {good.size() - 1, good.size() / 2, std::size_t{10}}) {
    const auto m =
        message([&] { railcosim::core::StateReader(good.substr(0, cut), "f", "tag-a", 41); });
    EXPECT_NE(m.find("checkpoint f: "), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
  std::string flipped = good;
  flipped[40] ^= 0x01;
  EXPECT_NE(message([&] {
              railcosim::core::StateReader(flipped, "f", "tag-a", 41);
            }).find("checksum mismatch"),
            std::string::npos);
  EXPECT_NE(message([&] {
              railcosim::core::StateReader(good, "f", "tag-b", 41);
            }).find("written by a run of another case"),
            std::string::npos);
  EXPECT_NE(
      message([&] { railcosim::core::StateReader(good, "f", "tag-a", 40); }).find("holds step 41"),
      std::string::npos);
  EXPECT_NE(message([&] {
              railcosim::core::StateReader("not a checkpoint", "f", "tag-a", 41);
            }).find("not a railcosim checkpoint"),
            std::string::npos);
  // A model of another layout: other record names, other sizes, records left over.
  EXPECT_NE(message([&] {
              railcosim::core::StateReader r(good, "f", "tag-a", 41);
              r.number("y");
            }).find("expected the number 'y', found the number 'x'"),
            std::string::npos);
  EXPECT_NE(message([&] {
              railcosim::core::StateReader r(good, "f", "tag-a", 41);
              r.number("x");
              r.integer("n");
              r.numbers("v", 4);
            }).find("'v' has 3 entries, the model has 4"),
            std::string::npos);
  EXPECT_NE(message([&] {
              railcosim::core::StateReader r(good, "f", "tag-a", 41);
              r.number("x");
              r.finish();
            }).find("left unread"),
            std::string::npos);
}

TEST(StateFile, WrittenAtomicallyAndCheckedAgainstTheRecordedChecksum) {
  const fs::path dir =
      fs::temp_directory_path() / ("railcosim-state-" + std::to_string(std::random_device{}()));
  const fs::path p = dir / "node" / "step-000000041.state";
  const auto info = railcosim::core::StateFile::write(p, sample());
  EXPECT_EQ(info.size_bytes, fs::file_size(p));
  EXPECT_EQ(railcosim::core::StateFile::read(p, "tag-a", 41, info.checksum).checksum(),
            info.checksum);
  EXPECT_NE(message([&] {
              railcosim::core::StateFile::read(p, "tag-a", 41, info.checksum + 1);
            }).find("not the file recorded"),
            std::string::npos);
  EXPECT_NE(message([&] {
              railcosim::core::StateFile::read(dir / "missing.state", "tag-a", 41);
            }).find("cannot open"),
            std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "node"), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(CaseFingerprint, OnlyTheEndTimeMayChange) {
  const std::string a =
      "run: {t_end_s: 1.0, dt_s: 0.001}\ntrain:\n  cars: [{name: a}, {name: b}]\n";
  const std::string b =
      "run: {t_end_s: 2.0, dt_s: 0.001}\ntrain:\n  cars: [{name: a}, {name: b}]\n";
  const std::string c =
      "run: {t_end_s: 1.0, dt_s: 0.002}\ntrain:\n  cars: [{name: a}, {name: c}]\n";
  const std::set<std::string> extendable = {"run.t_end_s"};
  const railcosim::config::CaseFingerprint fa(a, "a"), fb(b, "b"), fc(c, "c");
  EXPECT_EQ(fa.hash(extendable), fb.hash(extendable));
  EXPECT_NE(fa.hash(extendable), fc.hash(extendable));
  EXPECT_NE(fa.hash({}), fb.hash({}));
  EXPECT_TRUE(fa.differences(fb, extendable).empty());
  const auto d = fa.differences(fc, extendable);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], "run.dt_s (0.001 -> 0.002)");
  EXPECT_EQ(d[1], "train.cars[1].name (b -> c)");
}

struct CaseUnderTest {
  CouplerSettings settings;
  verification::VerificationSettings problem;
};

CaseUnderTest load(const std::vector<std::string>& overrides) {
  const std::string file = "added_mass_strong.yaml";
  const auto base = railcosim::config::CaseDocument::fromFile(std::string(RAILCOSIM_SOURCE_DIR) +
                                                              "/cases/verification/" + file);
  const auto doc = railcosim::config::CaseDocument::fromText(
      railcosim::config::applyOverrides(base.text(), file, overrides), file);
  return CaseUnderTest{config::readCouplerSettings(doc),
                       verification::readVerificationSettings(doc.text(), file)};
}

void expectSameStep(const StepReport& a, const StepReport& b) {
  ASSERT_EQ(a.iterations, b.iterations) << "step " << a.step;
  const Eigen::VectorXd ka = railcosim::core::flatten(a.kinematics),
                        kb = railcosim::core::flatten(b.kinematics);
  for (Eigen::Index i = 0; i < ka.size(); ++i) ASSERT_EQ(bits(ka[i]), bits(kb[i])) << a.step;
  const Eigen::VectorXd la = railcosim::core::flatten(a.loads),
                        lb = railcosim::core::flatten(b.loads);
  for (Eigen::Index i = 0; i < la.size(); ++i) ASSERT_EQ(bits(la[i]), bits(lb[i])) << a.step;
  for (std::size_t k = 0; k < a.records.size(); ++k) {
    ASSERT_EQ(bits(a.records[k].kinematics.relative), bits(b.records[k].kinematics.relative));
    ASSERT_EQ(a.records[k].columns, b.records[k].columns);
  }
}

class SchemeRestart : public ::testing::TestWithParam<const char*> {};

TEST_P(SchemeRestart, ContinuesBitIdenticallyFromACheckpoint) {
  const CaseUnderTest run =
      load({"coupling.acceleration=iqn_ils", std::string("coupling.scheme=") + GetParam(),
            "coupling.iqn_ils.reuse_steps=4"});
  const unsigned steps = run.settings.steps();
  const unsigned at = steps / 2;  // checkpoint after accepted step at - 1
  std::vector<StepReport> whole;
  std::string fluidState, structureState, schemeState;
  {
    verification::AddedMassFluidModel fluid(run.problem);
    verification::StructureModel structure(run.problem);
    testing::InProcessTransport transport(fluid, structure);
    CouplingScheme scheme(run.settings, transport);
    scheme.initialize(structure.outputs(), fluid.outputs());
    for (unsigned n = 0; n < steps; ++n) {
      whole.push_back(scheme.advance(n));
      if (n + 1 == at) {
        railcosim::core::StateWriter f("t", n), s("t", n), c("t", n);
        fluid.saveState(f);
        structure.saveState(s);
        scheme.saveState(c);
        fluidState = f.bytes();
        structureState = s.bytes();
        schemeState = c.bytes();
      }
    }
  }
  ASSERT_GT(whole[at - 1].records.back().columns, 0) << "the reuse window must matter";
  verification::AddedMassFluidModel fluid(run.problem);
  verification::StructureModel structure(run.problem);
  testing::InProcessTransport transport(fluid, structure);
  CouplingScheme scheme(run.settings, transport);
  scheme.initialize(structure.outputs(), fluid.outputs());
  railcosim::core::StateReader f(fluidState, "fluid", "t", at - 1),
      s(structureState, "structure", "t", at - 1), c(schemeState, "coupler", "t", at - 1);
  fluid.restoreState(f);
  structure.restoreState(s);
  scheme.restoreState(c);
  f.finish();
  s.finish();
  c.finish();
  for (unsigned n = at; n < steps; ++n) expectSameStep(scheme.advance(n), whole[n]);
}

INSTANTIATE_TEST_SUITE_P(Schemes, SchemeRestart, ::testing::Values("serial", "parallel"));

}  // namespace
}  // namespace railcosim::coupler::core
