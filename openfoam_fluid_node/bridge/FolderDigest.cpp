#include "openfoam_fluid_node/bridge/FolderDigest.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "common/core/Checksum.hpp"

namespace railcosim::openfoam::bridge {
namespace {

namespace fs = std::filesystem;

std::uint64_t mixU64(std::uint64_t h, std::uint64_t v) {
  return core::checksum64(std::string_view(reinterpret_cast<const char*>(&v), sizeof v), h);
}

[[noreturn]] void fail(const fs::path& p, const char* what) {
  throw std::runtime_error(std::string(what) + " " + p.string() + ": " + std::strerror(errno));
}

void syncPath(const fs::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
  if (fd < 0) fail(p, "cannot open");
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) fail(p, "cannot fsync");
}

}  // namespace

FolderDigest FolderDigest::of(const std::string& folder, bool sync) {
  const fs::path root(folder);
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    throw std::runtime_error("no folder " + folder);
  }
  std::vector<std::string> files;
  std::vector<fs::path> dirs{root};
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_directory(ec)) {
      dirs.push_back(it->path());
    } else if (it->is_regular_file(ec)) {
      files.push_back(fs::relative(it->path(), root, ec).generic_string());
    } else {
      throw std::runtime_error("not a regular file: " + it->path().string());
    }
  }
  if (ec) throw std::runtime_error("cannot list " + folder + ": " + ec.message());
  std::sort(files.begin(), files.end());
  FolderDigest d;
  std::uint64_t h = core::checksum64("");
  std::vector<char> buffer(1 << 20);
  for (const std::string& rel : files) {
    const fs::path p = root / rel;
    const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail(p, "cannot open");
    h = core::checksum64(rel, h);
    h = core::checksum64(std::string_view("\0", 1), h);
    std::uint64_t size = 0;
    for (;;) {
      const ssize_t n = ::read(fd, buffer.data(), buffer.size());
      if (n < 0) {
        ::close(fd);
        fail(p, "cannot read");
      }
      if (n == 0) break;
      h = core::checksum64(std::string_view(buffer.data(), static_cast<std::size_t>(n)), h);
      size += static_cast<std::uint64_t>(n);
    }
    if (sync && ::fsync(fd) != 0) {
      ::close(fd);
      fail(p, "cannot fsync");
    }
    ::close(fd);
    h = mixU64(h, size);
    d.bytes += size;
    ++d.files;
  }
  if (sync) {
    for (const auto& dir : dirs) syncPath(dir, O_RDONLY | O_DIRECTORY);
    syncPath(root.parent_path().empty() ? fs::path(".") : root.parent_path(),
             O_RDONLY | O_DIRECTORY);
  }
  d.digest = mixU64(h, d.files);
  return d;
}

FolderDigest FolderDigest::combine(const std::vector<FolderDigest>& ranks) {
  FolderDigest all;
  std::uint64_t h = core::checksum64("");
  for (const FolderDigest& r : ranks) {
    h = mixU64(mixU64(h, r.digest), r.bytes);
    all.bytes += r.bytes;
    all.files += r.files;
  }
  all.digest = mixU64(h, ranks.size());
  return all;
}

}  // namespace railcosim::openfoam::bridge
