// The contact table's start-up cache (docs/contact.md §3): a table read back is bit-identical to
// the built one, the key follows every input, and a bad file or folder never fails a run.
#include "dynamics_node/io/ContactTableCache.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "dynamics_node/core/contact/ContactTableKey.hpp"
#include "dynamics_node/core/profiles/PointProfile.hpp"
#include "dynamics_node/core/profiles/Rail60E1.hpp"
#include "dynamics_node/core/profiles/S1002Wheel.hpp"

namespace railcosim::dynamics {
namespace {

namespace fs = std::filesystem;
using contact::ContactGeometry;
using contact::ContactTable;
using contact::ContactTableGrid;
using contact::ContactTableKey;
using contact::ElasticMaterial;
using contact::WheelsetTrackParams;
using io::ContactTableCache;

/// A fresh folder under the test temp dir, removed again at the end of the test.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name)
      : path_(fs::path(::testing::TempDir()) /
              ("railcosim_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// Collects what the cache logs.
struct Messages {
  std::vector<std::string> info, warning;
  ContactTableCache::Log log() {
    return [this](ContactTableCache::Level level, const std::string& text) {
      (level == ContactTableCache::Level::Warning ? warning : info).push_back(text);
    };
  }
};

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Every field of every slot, compared as bits (the cache promises the same numbers exactly).
void expectSameLookups(const ContactTable& a, const ContactTable& b) {
  const double yMax_m = a.grid().yMax_mm * 1e-3, rollMax = a.grid().rollMax_rad;
  int compared = 0;
  // Beyond the table's edges too (clamped), and off the nodes (a step that is no divisor).
  for (double y = -1.1 * yMax_m; y <= 1.1 * yMax_m; y += 0.000237) {
    for (double roll = -1.1 * rollMax; roll <= 1.1 * rollMax; roll += 0.00097) {
      for (const contact::Side side : {contact::Side::Left, contact::Side::Right}) {
        std::array<contact::SlotState, ContactTable::kSlots> sa, sb;
        a.lookup(side, y, roll, sa);
        b.lookup(side, y, roll, sb);
        for (int k = 0; k < ContactTable::kSlots; ++k) {
          const auto& p = sa[static_cast<std::size_t>(k)];
          const auto& q = sb[static_cast<std::size_t>(k)];
          ASSERT_EQ(p.filled, q.filled) << "y " << y << " roll " << roll;
          for (const auto& [x, z] :
               std::vector<std::pair<double, double>>{{p.clearance_m, q.clearance_m},
                                                      {p.weight, q.weight},
                                                      {p.yContact_m, q.yContact_m},
                                                      {p.zContact_m, q.zContact_m},
                                                      {p.gamma_rad, q.gamma_rad},
                                                      {p.radius_m, q.radius_m},
                                                      {p.sWheel_m, q.sWheel_m},
                                                      {p.sRail_m, q.sRail_m},
                                                      {p.stiffness, q.stiffness},
                                                      {p.aCoef, q.aCoef},
                                                      {p.bCoef, q.bCoef},
                                                      {p.kalker.c11, q.kalker.c11},
                                                      {p.kalker.c22, q.kalker.c22},
                                                      {p.kalker.c23, q.kalker.c23},
                                                      {p.kalker.c33, q.kalker.c33},
                                                      {p.curvatureSumA_1pm, q.curvatureSumA_1pm},
                                                      {p.curvatureSumB_1pm, q.curvatureSumB_1pm}}) {
            ASSERT_TRUE(sameBits(x, z))
                << "y " << y << " roll " << roll << ": " << x << " vs " << z;
          }
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 10000);  // ~90 y x 46 roll x 2 sides x 2 slots at least
}

bool contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines) {
    if (l.find(part) != std::string::npos) return true;
  }
  return false;
}

/// The paper's wheel/rail pair (S1002 on 60E1 at 1:40, back-to-back 1353 mm).
struct PaperPair {
  profiles::S1002Wheel wheel;
  profiles::Rail60E1 rail;
  WheelsetTrackParams params = [] {
    WheelsetTrackParams p;
    p.flangeBack_mm = 1353.0;
    return p;
  }();
  ContactGeometry geometry{wheel, rail, wheel, rail, params};
};

/// A coarse grid: quick to build for the tests that only need some valid table.
ContactTableGrid coarseGrid() {
  ContactTableGrid g;
  g.yMax_mm = 10.0;
  g.yStep_mm = 1.0;
  g.rollNodes = 5;
  return g;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeFile(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

// The node's own grid: built (and stored) on the first start, read on the second, and the read
// table answers every lookup with the same bits as one built without the cache.
TEST(ContactTableCache, ReadBackGivesBitIdenticalLookups) {
  ScratchFolder dir("cache_roundtrip");
  PaperPair pair;
  const ContactTableGrid grid;
  const ElasticMaterial material;
  const ContactTable reference(pair.geometry, material, grid);

  Messages cold, warm;
  const auto built = ContactTableCache(dir.path(), cold.log()).table(pair.geometry, material, grid);
  EXPECT_TRUE(contains(cold.info, "contact table built")) << cold.info.size();
  EXPECT_TRUE(contains(cold.info, "stored in the cache"));
  const std::string key = ContactTableKey::of(pair.geometry, material, grid);
  EXPECT_TRUE(fs::exists(ContactTableCache(dir.path(), nullptr).fileFor(key)));

  const auto read = ContactTableCache(dir.path(), warm.log()).table(pair.geometry, material, grid);
  EXPECT_TRUE(contains(warm.info, "contact table read from the cache"));
  EXPECT_TRUE(cold.warning.empty() && warm.warning.empty());

  const auto a = reference.data(), b = read->data();
  EXPECT_TRUE(sameBits(a.value, b.value) && sameBits(a.slope, b.slope) &&
              sameBits(a.rollSlope, b.rollSlope));
  EXPECT_TRUE(sameBits(a.yMin_m, b.yMin_m) && sameBits(a.yStep_m, b.yStep_m) &&
              sameBits(a.rollMin_rad, b.rollMin_rad) && sameBits(a.rollStep_rad, b.rollStep_rad) &&
              sameBits(a.r0_m, b.r0_m));
  expectSameLookups(reference, *read);
  expectSameLookups(reference, *built);
}

// Same inputs, other objects: the same key (else the cache would never hit). Each input the
// table depends on, changed alone: another key (else a stale table would be read silently).
TEST(ContactTableCache, KeyChangesWithEveryInput) {
  const profiles::S1002Wheel s1002;
  const profiles::Rail60E1 rail60;
  // Point-profile copies of the built-in pair, so that one point can be moved.
  auto sampled = [](const profiles::Profile& p, double dz_mm, std::size_t moved) {
    std::vector<double> s, z;
    for (double x = p.sMin_mm(); x <= p.sMax_mm() + 1e-9; x += 0.5) {
      s.push_back(x);
      z.push_back(p.evaluate(x).z_mm);
    }
    z.at(moved) += dz_mm;
    return profiles::PointProfile("sampled " + p.name(), s, z);
  };
  const profiles::PointProfile wheel = sampled(s1002, 0.0, 100);
  const profiles::PointProfile rail = sampled(rail60, 0.0, 40);
  // 1 µm on one point of each profile: far below anything a drawing states.
  const profiles::PointProfile wheelMoved = sampled(s1002, 1e-3, 100);
  const profiles::PointProfile railMoved = sampled(rail60, 1e-3, 40);

  const WheelsetTrackParams params;
  const ElasticMaterial material;
  const ContactTableGrid grid;
  auto key = [&](const profiles::Profile& w, const profiles::Profile& r,
                 const WheelsetTrackParams& p, const ElasticMaterial& m,
                 const ContactTableGrid& g) {
    const ContactGeometry geometry(w, r, w, r, p);
    return ContactTableKey::of(geometry, m, g);
  };
  const std::string base = key(wheel, rail, params, material, grid);
  EXPECT_EQ(base.size(), 32u);
  EXPECT_EQ(base, key(sampled(s1002, 0.0, 100), sampled(rail60, 0.0, 40), params, material, grid));

  std::vector<std::pair<std::string, std::string>> changed;
  changed.emplace_back("wheel point", key(wheelMoved, rail, params, material, grid));
  changed.emplace_back("rail point", key(wheel, railMoved, params, material, grid));
  changed.emplace_back("built-in wheel", key(s1002, rail, params, material, grid));
  changed.emplace_back("built-in rail", key(wheel, rail60, params, material, grid));
  auto withParam = [&](const char* name, const std::function<void(WheelsetTrackParams&)>& f) {
    WheelsetTrackParams p = params;
    f(p);
    changed.emplace_back(name, key(wheel, rail, p, material, grid));
  };
  withParam("gauge", [](auto& p) { p.gauge_mm += 1.0; });
  withParam("gauge depth", [](auto& p) { p.gaugeDepth_mm += 1.0; });
  withParam("back-to-back", [](auto& p) { p.flangeBack_mm = 1353.0; });
  withParam("taping offset", [](auto& p) { p.tapingOffset_mm += 0.5; });
  withParam("r0", [](auto& p) { p.r0_mm = 430.0; });
  withParam("inclination", [](auto& p) { p.inclination_rad = std::atan(1.0 / 20.0); });
  withParam("flange split", [](auto& p) { p.flangeSplit_mm = -21.0; });
  withParam("search step", [](auto& p) { p.searchStep_mm = 0.1; });
  withParam("wheel search min", [](auto& p) { p.wheelSearchMin_mm = -67.0; });
  withParam("two-point tolerance", [](auto& p) { p.twoPointTolerance_mm = 0.02; });
  auto withMaterial = [&](const char* name, const std::function<void(ElasticMaterial&)>& f) {
    ElasticMaterial m = material;
    f(m);
    changed.emplace_back(name, key(wheel, rail, params, m, grid));
  };
  withMaterial("Young's modulus", [](auto& m) { m.youngsModulus_Pa = 206e9; });
  withMaterial("Poisson", [](auto& m) { m.poisson = 0.28; });
  auto withGrid = [&](const char* name, const std::function<void(ContactTableGrid&)>& f) {
    ContactTableGrid g = grid;
    f(g);
    changed.emplace_back(name, key(wheel, rail, params, material, g));
  };
  withGrid("y max", [](auto& g) { g.yMax_mm = 12.0; });
  withGrid("y step", [](auto& g) { g.yStep_mm = 0.05; });
  withGrid("roll max", [](auto& g) { g.rollMax_rad = 0.03; });
  withGrid("roll nodes", [](auto& g) { g.rollNodes = 23; });
  for (std::size_t i = 0; i < changed.size(); ++i) {
    EXPECT_NE(changed[i].second, base) << changed[i].first;
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_NE(changed[i].second, changed[j].second)
          << changed[i].first << " / " << changed[j].first;
    }
  }
}

// Files that must not be used: each is ignored with a warning, never thrown; table() then
// builds the table and replaces the file with a good one.
TEST(ContactTableCache, BadFilesAreIgnoredAndRebuilt) {
  ScratchFolder dir("cache_bad_files");
  PaperPair pair;
  const ContactTableGrid grid = coarseGrid();
  const ElasticMaterial material;
  const std::string key = ContactTableKey::of(pair.geometry, material, grid);
  const ContactTableCache quiet(dir.path(), nullptr);
  const fs::path file = quiet.fileFor(key);
  ASSERT_TRUE(quiet.write(key, ContactTable(pair.geometry, material, grid)));
  const std::string good = readFile(file);
  ASSERT_GT(good.size(), 1000u);
  ASSERT_NE(quiet.read(key, material, grid), nullptr);

  // A table of another grid, stored under its own key, then renamed to this key's file.
  ContactTableGrid other = grid;
  other.yStep_mm = 2.0;
  const std::string otherKey = ContactTableKey::of(pair.geometry, material, other);
  ASSERT_TRUE(quiet.write(otherKey, ContactTable(pair.geometry, material, other)));
  const std::string foreignTable = readFile(quiet.fileFor(otherKey));

  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  std::string flippedHeader = good;
  flippedHeader[9] ^= 0x01;  // the format version
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"truncated", good.substr(0, good.size() / 2)},
      {"truncated to the header", good.substr(0, 12)},
      {"empty", ""},
      {"flipped byte", flipped},
      {"flipped header byte", flippedHeader},
      {"another key's table", foreignTable},
      {"foreign file", std::string(5000, 'x')},
  };
  for (const auto& [what, bytes] : bad) {
    SCOPED_TRACE(what);
    writeFile(file, bytes);
    Messages m;
    const ContactTableCache cache(dir.path(), m.log());
    std::unique_ptr<ContactTable> table;
    EXPECT_NO_THROW(table = cache.read(key, material, grid));
    EXPECT_EQ(table, nullptr);
    EXPECT_TRUE(contains(m.warning, "ignored, the table is built again")) << m.warning.size();

    m.warning.clear();
    EXPECT_NO_THROW(table = cache.table(pair.geometry, material, grid));
    ASSERT_NE(table, nullptr);
    EXPECT_TRUE(contains(m.info, "contact table built"));
    EXPECT_EQ(readFile(file), good);  // rebuilt and stored again, the same bytes
  }
}

// A folder that cannot be created (its parent is a file; works also as root, where permissions
// do not stop a write): the table is built and returned, one warning, nothing thrown.
TEST(ContactTableCache, UnwritableFolderIsAWarning) {
  ScratchFolder dir("cache_unwritable");
  writeFile(dir.path() / "a_file", "not a folder");
  PaperPair pair;
  const ContactTableGrid grid = coarseGrid();
  Messages m;
  const ContactTableCache cache(dir.path() / "a_file" / "cache", m.log());
  std::unique_ptr<ContactTable> table;
  EXPECT_NO_THROW(table = cache.table(pair.geometry, ElasticMaterial{}, grid));
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(m.warning.size(), 1u);
  EXPECT_NE(m.warning[0].find("cannot store"), std::string::npos) << m.warning[0];
  EXPECT_TRUE(contains(m.info, "contact table built"));
  expectSameLookups(ContactTable(pair.geometry, ElasticMaterial{}, grid), *table);
}

// Under a file size limit below the table's size (ulimit -f) a write would kill the process
// with SIGXFSZ: the cache does not try, warns, and the table is still returned.
TEST(ContactTableCache, FileSizeLimitIsAWarning) {
  ScratchFolder dir("cache_fsize");
  PaperPair pair;
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 4096;  // bytes; the coarse table's file is about 170 kB
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  Messages m;
  std::unique_ptr<ContactTable> table;
  EXPECT_NO_THROW(table = ContactTableCache(dir.path(), m.log())
                              .table(pair.geometry, ElasticMaterial{}, coarseGrid()));
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &saved), 0);
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(m.warning.size(), 1u);
  EXPECT_NE(m.warning[0].find("file size limit"), std::string::npos) << m.warning[0];
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

// An empty folder name is "no cache": built, nothing written, no warning.
TEST(ContactTableCache, EmptyFolderMeansNoCache) {
  PaperPair pair;
  Messages m;
  const ContactTableCache cache(fs::path(), m.log());
  const auto table = cache.table(pair.geometry, ElasticMaterial{}, coarseGrid());
  ASSERT_NE(table, nullptr);
  EXPECT_TRUE(m.warning.empty());
  EXPECT_TRUE(contains(m.info, "no cache"));
}

// RAILCOSIM_CACHE_DIR wins (empty: no cache), then XDG_CACHE_HOME, then HOME/.cache.
TEST(ContactTableCache, FolderFromEnvironment) {
  auto saved = [](const char* name) -> std::pair<bool, std::string> {
    const char* v = std::getenv(name);
    return {v != nullptr, v ? v : ""};
  };
  const auto cacheDir = saved("RAILCOSIM_CACHE_DIR"), xdg = saved("XDG_CACHE_HOME"),
             home = saved("HOME");
  ::setenv("HOME", "/home/someone", 1);
  ::setenv("XDG_CACHE_HOME", "/xdg", 1);
  ::setenv("RAILCOSIM_CACHE_DIR", "/elsewhere", 1);
  EXPECT_EQ(ContactTableCache::folderFromEnvironment(), fs::path("/elsewhere"));
  ::setenv("RAILCOSIM_CACHE_DIR", "", 1);
  EXPECT_TRUE(ContactTableCache::folderFromEnvironment().empty());
  ::unsetenv("RAILCOSIM_CACHE_DIR");
  EXPECT_EQ(ContactTableCache::folderFromEnvironment(), fs::path("/xdg/railcosim"));
  ::setenv("XDG_CACHE_HOME", "", 1);
  EXPECT_EQ(ContactTableCache::folderFromEnvironment(), fs::path("/home/someone/.cache/railcosim"));
  auto restore = [](const char* name, const std::pair<bool, std::string>& v) {
    if (v.first) {
      ::setenv(name, v.second.c_str(), 1);
    } else {
      ::unsetenv(name);
    }
  };
  restore("RAILCOSIM_CACHE_DIR", cacheDir);
  restore("XDG_CACHE_HOME", xdg);
  restore("HOME", home);
}

}  // namespace railcosim::dynamics
