#include "coupler_node/core/CheckpointStore.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "common/core/CheckpointError.hpp"
#include "common/core/StateRecordType.hpp"

namespace railcosim::coupler::core {
namespace {

std::int64_t bitsOf(std::uint64_t v) {
  std::int64_t out = 0;
  std::memcpy(&out, &v, sizeof out);
  return out;
}
std::uint64_t unsignedOf(std::int64_t v) {
  std::uint64_t out = 0;
  std::memcpy(&out, &v, sizeof out);
  return out;
}

/// The case tag in the header of a state file (magic, format version, tag size, tag); empty if
/// the file cannot be read that far.
std::string tagOf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[sizeof(railcosim::core::kStateMagic) - 1] = {};
  std::uint32_t version = 0;
  std::uint64_t size = 0;
  if (!in.read(magic, sizeof magic) ||
      std::memcmp(magic, railcosim::core::kStateMagic, sizeof magic) != 0 ||
      !in.read(reinterpret_cast<char*>(&version), sizeof version) ||
      !in.read(reinterpret_cast<char*>(&size), sizeof size) || size > 1024) {
    return {};
  }
  std::string tag(size, '\0');
  if (!in.read(tag.data(), static_cast<std::streamsize>(size))) return {};
  return tag;
}

}  // namespace

CheckpointStore::CheckpointStore(std::filesystem::path resultsDir, std::string tag, int keep)
    : dir_(std::move(resultsDir) / "checkpoints" / "coupler"), tag_(std::move(tag)), keep_(keep) {}

std::filesystem::path CheckpointStore::path(std::uint32_t step) const {
  char name[32];
  std::snprintf(name, sizeof name, "step-%09u.state", static_cast<unsigned>(step));
  return dir_ / name;
}

std::vector<std::uint32_t> CheckpointStore::allSteps() const {
  std::vector<std::uint32_t> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string f = e.path().filename().string();
    unsigned n = 0;
    if (f.size() == 20 && std::sscanf(f.c_str(), "step-%9u.state", &n) == 1) out.push_back(n);
  }
  std::sort(out.rbegin(), out.rend());
  return out;
}

std::vector<std::uint32_t> CheckpointStore::steps() const {
  std::vector<std::uint32_t> out;
  for (const auto s : allSteps()) {
    if (tagOf(path(s)) == tag_) out.push_back(s);
  }
  return out;
}

void CheckpointStore::clear() {
  for (const auto s : allSteps()) {
    std::error_code ec;
    std::filesystem::remove(path(s), ec);
  }
}

void CheckpointStore::removeAfter(std::uint32_t step) {
  for (const auto s : steps()) {
    if (s <= step) continue;
    std::error_code ec;
    std::filesystem::remove(path(s), ec);
  }
}

std::uint32_t CheckpointStore::keepFrom() const {
  const auto s = steps();
  if (s.empty()) return 0;
  return s[std::min<std::size_t>(s.size(), static_cast<std::size_t>(keep_)) - 1];
}

railcosim::core::StateFileInfo CheckpointStore::write(
    const CheckpointRecord& r, const std::function<void(railcosim::core::StateWriter&)>& state) {
  railcosim::core::StateWriter out(tag_, r.step);
  out.put("run.time_s", r.time_s);
  out.put("run.statistics",
          std::vector<double>{static_cast<double>(r.accepted), static_cast<double>(r.iterations),
                              static_cast<double>(r.maxIterations),
                              static_cast<double>(r.notConverged)});
  out.putInteger("results.timeseries_bytes", static_cast<std::int64_t>(r.positions.timeseries));
  out.putInteger("results.iterations_bytes", static_cast<std::int64_t>(r.positions.iterations));
  out.putInteger("results.residuals_bytes", static_cast<std::int64_t>(r.positions.residuals));
  out.putInteger("results.channels", static_cast<std::int64_t>(r.channels.size()));
  for (const auto& c : r.channels) {
    out.putText("channel.name", c.name);
    out.putText("channel.unit", c.unit);
    out.putText("channel.node", c.node);
  }
  out.putInteger("nodes", static_cast<std::int64_t>(r.nodes.size()));
  for (const auto& n : r.nodes) {
    out.putText("node.name", n.node);
    out.putText("node.role", n.role);
    out.putText("node.host", n.host);
    out.putText("node.file", n.file);
    out.putInteger("node.checksum", bitsOf(n.checksum));
    out.putInteger("node.size_bytes", static_cast<std::int64_t>(n.size_bytes));
    out.put("node.write_s", n.write_s);
  }
  state(out);
  const railcosim::core::StateFileInfo info = railcosim::core::StateFile::write(path(r.step), out);
  // Complete checkpoints beyond `keep`, oldest first. Only files of this store's naming.
  const auto all = steps();
  for (std::size_t i = static_cast<std::size_t>(keep_); i < all.size(); ++i) {
    std::error_code ec;
    std::filesystem::remove(path(all[i]), ec);
  }
  return info;
}

railcosim::core::StateReader CheckpointStore::open(std::uint32_t step, CheckpointRecord& r) const {
  railcosim::core::StateReader in = railcosim::core::StateFile::read(path(step), tag_, step);
  r = CheckpointRecord{};
  r.step = step;
  r.time_s = in.number("run.time_s");
  const auto stats = in.numbers("run.statistics", 4);
  r.accepted = static_cast<std::uint64_t>(stats[0]);
  r.iterations = static_cast<std::uint64_t>(stats[1]);
  r.maxIterations = static_cast<std::uint64_t>(stats[2]);
  r.notConverged = static_cast<std::uint64_t>(stats[3]);
  r.positions.timeseries = static_cast<std::uint64_t>(in.integer("results.timeseries_bytes"));
  r.positions.iterations = static_cast<std::uint64_t>(in.integer("results.iterations_bytes"));
  r.positions.residuals = static_cast<std::uint64_t>(in.integer("results.residuals_bytes"));
  const auto channels = in.integer("results.channels");
  if (channels < 0 || channels > 100000) in.fail("implausible channel count");
  for (std::int64_t i = 0; i < channels; ++i) {
    ChannelColumn c;
    c.name = in.text("channel.name");
    c.unit = in.text("channel.unit");
    c.node = in.text("channel.node");
    r.channels.push_back(std::move(c));
  }
  const auto nodes = in.integer("nodes");
  if (nodes < 0 || nodes > 8) in.fail("implausible node count");
  for (std::int64_t i = 0; i < nodes; ++i) {
    NodeCheckpoint n;
    n.node = in.text("node.name");
    n.role = in.text("node.role");
    n.host = in.text("node.host");
    n.file = in.text("node.file");
    n.checksum = unsignedOf(in.integer("node.checksum"));
    n.size_bytes = static_cast<std::uint64_t>(in.integer("node.size_bytes"));
    n.write_s = in.number("node.write_s");
    r.nodes.push_back(std::move(n));
  }
  return in;
}

}  // namespace railcosim::coupler::core
