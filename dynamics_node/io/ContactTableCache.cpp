#include "dynamics_node/io/ContactTableCache.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

#include "common/core/WriteAll.hpp"
#include "dynamics_node/core/contact/ContactTableKey.hpp"

namespace railcosim::dynamics::io {
namespace {

constexpr char kMagic[8] = {'R', 'C', 'S', 'C', 'T', 'A', 'B', '\n'};
constexpr std::uint64_t kMaxFile_bytes = std::uint64_t{1} << 30;  // far above any real table

// FNV-1a over 64-bit words in four interleaved lanes, fed in pieces (a single FNV chain over
// the ~10 MB of a table costs ~10 ms): any changed byte changes its lane's hash, since xor and
// the odd multiplier are bijections; the tail bytes go through lane 0.
class Checksum {
 public:
  void add(const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    total_ += size;
    if (buffered_ > 0) {
      const std::size_t n = std::min(size, sizeof buffer_ - buffered_);
      std::memcpy(buffer_ + buffered_, p, n);
      buffered_ += n;
      p += n;
      size -= n;
      if (buffered_ < sizeof buffer_) return;
      block(buffer_);
      buffered_ = 0;
    }
    for (; size >= sizeof buffer_; p += sizeof buffer_, size -= sizeof buffer_) block(p);
    std::memcpy(buffer_, p, size);
    buffered_ = size;
  }
  std::uint64_t value() const {
    std::uint64_t l0 = lane_[0];
    for (std::size_t i = 0; i < buffered_; ++i) {
      l0 = (l0 ^ static_cast<unsigned char>(buffer_[i])) * kPrime;
    }
    std::uint64_t h = 14695981039346656037ull;
    for (const std::uint64_t l : {l0, lane_[1], lane_[2], lane_[3]}) {
      for (int b = 0; b < 8; ++b) h = (h ^ ((l >> (8 * b)) & 0xffu)) * kPrime;
    }
    return h ^ total_;
  }

 private:
  static constexpr std::uint64_t kPrime = 1099511628211ull;
  void block(const char* p) {
    for (int k = 0; k < 4; ++k) {
      std::uint64_t w;
      std::memcpy(&w, p + 8 * k, 8);
      lane_[k] = (lane_[k] ^ w) * kPrime;
    }
  }
  std::uint64_t lane_[4] = {14695981039346656037ull, 0x6c62272e07bb0142ull, 0x9e3779b97f4a7c15ull,
                            0xc2b2ae3d27d4eb4full};
  char buffer_[32] = {};
  std::size_t buffered_ = 0;
  std::uint64_t total_ = 0;
};

class Writer {
 public:
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void i64(std::int64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void array(const std::vector<double>& v) {
    u64(v.size());
    raw(v.data(), v.size() * sizeof(double));
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

/// Reads the records Writer wrote straight from the file into their destination (the arrays
/// are most of the file: no second copy), summing what it reads; every read is bounds-checked
/// against the file size (throws std::runtime_error).
class Reader {
 public:
  Reader(std::ifstream& in, std::uint64_t size) : in_(in), left_(size) {}
  void raw(void* p, std::size_t n, bool sum = true) {
    if (n > left_) throw std::runtime_error("truncated");
    in_.read(static_cast<char*>(p), static_cast<std::streamsize>(n));
    if (in_.gcount() != static_cast<std::streamsize>(n)) throw std::runtime_error("read failed");
    left_ -= n;
    if (sum) sum_.add(p, n);
  }
  std::uint64_t u64() {
    std::uint64_t v;
    raw(&v, sizeof v);
    return v;
  }
  std::int64_t i64() {
    std::int64_t v;
    raw(&v, sizeof v);
    return v;
  }
  double f64() {
    double v;
    raw(&v, sizeof v);
    return v;
  }
  std::vector<double> array() {
    const std::uint64_t n = u64();
    if (n > left_ / sizeof(double)) throw std::runtime_error("array longer than the file");
    std::vector<double> v(static_cast<std::size_t>(n));
    raw(v.data(), v.size() * sizeof(double));
    return v;
  }
  /// The stored checksum (the last 8 bytes) equals the sum of everything before it.
  bool verifies() {
    std::uint64_t stored;
    raw(&stored, sizeof stored, false);
    return left_ == 0 && stored == sum_.value();
  }

 private:
  std::ifstream& in_;
  std::uint64_t left_;
  Checksum sum_;
};

int narrow(std::int64_t v) {
  if (v < 0 || v > 1000000) throw std::runtime_error("node count out of range");
  return static_cast<int>(v);
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string formatSeconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", s);
  return buf;
}

}  // namespace

ContactTableCache::ContactTableCache(std::filesystem::path folder, Log log)
    : folder_(std::move(folder)), log_(std::move(log)) {}

std::filesystem::path ContactTableCache::folderFromEnvironment() {
  if (const char* dir = std::getenv(kEnvironmentVariable)) return dir;  // "" = no cache
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return std::filesystem::path(xdg) / "railcosim";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::filesystem::path(home) / ".cache" / "railcosim";
  return {};
}

std::filesystem::path ContactTableCache::fileFor(const std::string& key) const {
  return folder_ / ("contact-table-v" + std::to_string(kFormatVersion) + "-" + key + ".bin");
}

void ContactTableCache::say(Level level, const std::string& text) const {
  if (log_) log_(level, text);
}

std::unique_ptr<contact::ContactTable> ContactTableCache::table(
    const contact::ContactGeometry& geometry, const contact::ElasticMaterial& material,
    const contact::ContactTableGrid& grid) const {
  const auto t0 = std::chrono::steady_clock::now();
  if (folder_.empty()) {
    auto built = std::make_unique<contact::ContactTable>(geometry, material, grid);
    say(Level::Info, "contact table built in " + formatSeconds(secondsSince(t0)) +
                         " (no cache: " + kEnvironmentVariable + " is empty)");
    return built;
  }
  const std::string key = contact::ContactTableKey::of(geometry, material, grid);
  if (auto stored = read(key, material, grid)) {
    say(Level::Info, "contact table read from the cache " + fileFor(key).string() + " in " +
                         formatSeconds(secondsSince(t0)));
    return stored;
  }
  auto built = std::make_unique<contact::ContactTable>(geometry, material, grid);
  const double build_s = secondsSince(t0);
  const bool stored = write(key, *built);
  say(Level::Info, "contact table built in " + formatSeconds(build_s) +
                       (stored ? ", stored in the cache " + fileFor(key).string() : ""));
  return built;
}

std::unique_ptr<contact::ContactTable> ContactTableCache::read(
    const std::string& key, const contact::ElasticMaterial& material,
    const contact::ContactTableGrid& grid) const {
  const std::filesystem::path path = fileFor(key);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return nullptr;  // not stored yet
  auto ignore = [&](const std::string& why) -> std::unique_ptr<contact::ContactTable> {
    say(Level::Warning, "contact table cache: " + path.string() + ": " + why +
                            "; ignored, the table is built again");
    return nullptr;
  };
  if (size > kMaxFile_bytes) return ignore("larger than any contact table");
  if (size < sizeof kMagic + 2 * sizeof(std::uint64_t)) return ignore("not a contact table file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return ignore("cannot be opened");
  try {
    Reader r(in, size);
    char magic[sizeof kMagic];
    r.raw(magic, sizeof magic);
    if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) return ignore("not a contact table file");
    if (r.u64() != kFormatVersion) return ignore("another file format version");
    const std::uint64_t keyLength = r.u64();
    if (keyLength != key.size()) return ignore("stored under another key");
    std::string storedKey(key.size(), '\0');
    r.raw(storedKey.data(), storedKey.size());
    if (storedKey != key) return ignore("stored under another key");
    contact::ContactTableData d;
    d.grid.yMax_mm = r.f64();
    d.grid.yStep_mm = r.f64();
    d.grid.rollMax_rad = r.f64();
    d.grid.rollNodes = narrow(r.i64());
    d.material.youngsModulus_Pa = r.f64();
    d.material.poisson = r.f64();
    d.r0_m = r.f64();
    d.yNodes = narrow(r.i64());
    d.rollNodes = narrow(r.i64());
    d.quantities = narrow(r.i64());
    d.yMin_m = r.f64();
    d.yStep_m = r.f64();
    d.rollMin_rad = r.f64();
    d.rollStep_rad = r.f64();
    d.value = r.array();
    d.slope = r.array();
    d.rollSlope = r.array();
    if (!r.verifies()) return ignore("checksum differs (damaged, or bytes left over)");
    if (!sameBits(d.grid.yMax_mm, grid.yMax_mm) || !sameBits(d.grid.yStep_mm, grid.yStep_mm) ||
        !sameBits(d.grid.rollMax_rad, grid.rollMax_rad) || d.grid.rollNodes != grid.rollNodes ||
        !sameBits(d.material.youngsModulus_Pa, material.youngsModulus_Pa) ||
        !sameBits(d.material.poisson, material.poisson)) {
      return ignore("grid or material differ from the key's");
    }
    return std::make_unique<contact::ContactTable>(std::move(d));
  } catch (const std::exception& e) {  // truncated, or sizes that do not fit the grid
    return ignore(e.what());
  }
}

bool ContactTableCache::write(const std::string& key, const contact::ContactTable& table) const {
  const contact::ContactTableData d = table.data();
  Writer w;
  w.raw(kMagic, sizeof kMagic);
  w.u64(kFormatVersion);
  w.u64(key.size());
  w.raw(key.data(), key.size());
  w.f64(d.grid.yMax_mm);
  w.f64(d.grid.yStep_mm);
  w.f64(d.grid.rollMax_rad);
  w.i64(d.grid.rollNodes);
  w.f64(d.material.youngsModulus_Pa);
  w.f64(d.material.poisson);
  w.f64(d.r0_m);
  w.i64(d.yNodes);
  w.i64(d.rollNodes);
  w.i64(d.quantities);
  w.f64(d.yMin_m);
  w.f64(d.yStep_m);
  w.f64(d.rollMin_rad);
  w.f64(d.rollStep_rad);
  w.array(d.value);
  w.array(d.slope);
  w.array(d.rollSlope);
  Checksum sum;
  sum.add(w.bytes().data(), w.bytes().size());
  w.u64(sum.value());
  const std::string& image = w.bytes();

  const std::filesystem::path path = fileFor(key);
  auto fail = [&](const std::string& what, int err) {
    say(Level::Warning, "contact table cache: cannot store " + path.string() + " (" + what + ": " +
                            std::strerror(err) +
                            "); the run goes on, the next start builds the table again");
    return false;
  };
  // Under a file size limit (ulimit -f) a longer write would kill the process (SIGXFSZ).
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      limit.rlim_cur < image.size()) {
    return fail("the file size limit (ulimit -f) is below the table's size", EFBIG);
  }
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec) return fail("cannot create the folder", ec.value());
  // A unique temporary name (parallel runs may store the same key at once), renamed over the
  // final name: a reader sees the old file, no file or the whole new one.
  std::string tmp = (folder_ / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) return fail("cannot create a temporary file", errno);
  ::fchmod(fd, 0644);  // mkstemp makes it 0600; the cache holds nothing private
  if (const int err = railcosim::core::writeAll(fd, image); err != 0) {
    ::close(fd);
    ::unlink(tmp.c_str());
    return fail("write failed", err);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    return fail("write failed", err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    return fail("rename failed", err);
  }
  return true;
}

}  // namespace railcosim::dynamics::io
