#include "common/config/BoundedFile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "common/config/ConfigError.hpp"
#include "common/config/Excerpt.hpp"

namespace railcosim::config {
namespace {

/// Closes the descriptor on every path out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a named pipe";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string BoundedFile::read(const std::string& path, std::size_t maxBytes,
                              const std::string& what) {
  const std::string name = quoted(path, 200);
  if (path.empty()) throw ConfigError(what + ": empty file name");
  // O_NONBLOCK: opening a FIFO with no writer must not hang; the mode check below refuses it.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) {
    throw ConfigError(name + ": cannot open the " + what + ": " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    throw ConfigError(name + ": cannot read the " + what + ": " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) {
    throw ConfigError(name + ": the " + what + " is " + kindOf(st.st_mode) +
                      "; allowed: a regular file");
  }
  if (static_cast<unsigned long long>(st.st_size) > maxBytes) {
    throw ConfigError(name + ": the " + what + " has " + std::to_string(st.st_size) +
                      " bytes; allowed: at most " + std::to_string(maxBytes));
  }
  std::string out;
  out.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  // Read at most maxBytes + 1 even if the file grows meanwhile.
  while (got <= maxBytes) {
    if (got == out.size()) out.resize(std::min(maxBytes + 1, out.size() + 4096));
    const ssize_t n = ::read(fd.get(), &out[got], out.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw ConfigError(name + ": cannot read the " + what + ": " + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > maxBytes) {
    throw ConfigError(name + ": the " + what + " has more than " + std::to_string(maxBytes) +
                      " bytes; allowed: at most " + std::to_string(maxBytes));
  }
  out.resize(got);
  return out;
}

}  // namespace railcosim::config
