#include "coupler_node/core/SpaceReserve.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <string>
#include <utility>
#include <vector>

#include "coupler_node/core/ResultsWriteError.hpp"

namespace railcosim::coupler::core {
namespace {

/// Writes `bytes` zeros; returns 0 or the errno of the failed write.
int writeZeros(int fd, std::uint64_t bytes) {
  const std::vector<char> zeros(4096, 0);
  std::uint64_t done = 0;
  while (done < bytes) {
    const std::size_t chunk =
        static_cast<std::size_t>(std::min<std::uint64_t>(zeros.size(), bytes - done));
    const ssize_t n = ::write(fd, zeros.data(), chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : ENOSPC;
    done += static_cast<std::uint64_t>(n);
  }
  return ::fsync(fd) == 0 || errno == EINVAL ? 0 : errno;
}

}  // namespace

SpaceReserve::SpaceReserve(std::filesystem::path path, std::uint64_t bytes)
    : path_(std::move(path)) {
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) throw ResultsWriteError(path_, errno, " (space reserve of the results folder)");
  held_ = true;
  // posix_fallocate returns the error number; filesystems without fallocate get written zeros.
  int err = ::posix_fallocate(fd, 0, static_cast<off_t>(bytes));
  if (err == EOPNOTSUPP || err == ENOSYS || err == EINVAL) err = writeZeros(fd, bytes);
  if (::close(fd) != 0 && err == 0 && errno != EINTR) err = errno;
  if (err != 0) {
    release();
    throw ResultsWriteError(path_, err, " (space reserve of the results folder)");
  }
}

SpaceReserve::~SpaceReserve() {
  release();
}

void SpaceReserve::release() noexcept {
  if (!held_) return;
  held_ = false;
  ::unlink(path_.c_str());
}

}  // namespace railcosim::coupler::core
