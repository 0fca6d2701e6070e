#include "coupler_node/core/CheckedAppendFile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>
#include <utility>

#include "coupler_node/core/ResultsWriteError.hpp"

namespace railcosim::coupler::core {

CheckedAppendFile::CheckedAppendFile(std::filesystem::path path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw ResultsWriteError(path_, errno);
}

CheckedAppendFile CheckedAppendFile::openExisting(std::filesystem::path path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw ResultsWriteError(path, errno, " (opening it to continue the run)");
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw ResultsWriteError(path, err);
  }
  return CheckedAppendFile(std::move(path), fd, static_cast<std::uint64_t>(st.st_size));
}

void CheckedAppendFile::truncate(std::uint64_t size) {
  if (fd_ < 0) throw ResultsWriteError(path_, EBADF, " (file already closed)");
  if (::ftruncate(fd_, static_cast<off_t>(size)) != 0) {
    throw ResultsWriteError(path_, errno, " (cutting it back to the checkpoint)");
  }
  size_ = size;
}

CheckedAppendFile::~CheckedAppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

CheckedAppendFile::CheckedAppendFile(CheckedAppendFile&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      size_(std::exchange(other.size_, 0)) {}

CheckedAppendFile& CheckedAppendFile::operator=(CheckedAppendFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    size_ = std::exchange(other.size_, 0);
  }
  return *this;
}

void CheckedAppendFile::append(std::string_view records) {
  if (fd_ < 0) throw ResultsWriteError(path_, EBADF, " (file already closed)");
  std::size_t done = 0;
  while (done < records.size()) {
    const ssize_t n = ::write(fd_, records.data() + done, records.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    // A short write is followed by the call that reports why (ENOSPC, EFBIG); n == 0 is not
    // expected from a regular file and is reported as no space.
    const int err = n < 0 ? errno : ENOSPC;
    std::string detail;
    struct stat st {};
    if (done > 0 && ::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode) &&
        ::ftruncate(fd_, static_cast<off_t>(size_)) != 0) {
      detail = "; cutting it back to its last complete row failed too: " +
               std::system_category().message(errno);
    }
    throw ResultsWriteError(path_, err, detail);
  }
  size_ += records.size();
}

void CheckedAppendFile::sync() {
  if (fd_ < 0) return;
  // EINVAL: the file (a pipe, /dev/full) cannot be synced; nothing was lost by that.
  if (::fsync(fd_) != 0 && errno != EINVAL) throw ResultsWriteError(path_, errno);
}

void CheckedAppendFile::close() {
  if (fd_ < 0) return;
  sync();
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0 && errno != EINTR) throw ResultsWriteError(path_, errno);
}

}  // namespace railcosim::coupler::core
