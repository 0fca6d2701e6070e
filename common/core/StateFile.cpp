#include "common/core/StateFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/core/CheckpointError.hpp"
#include "common/core/WriteAll.hpp"

namespace railcosim::core {
namespace {

[[noreturn]] void osFail(const std::filesystem::path& p, const std::string& what, int err) {
  throw CheckpointError("checkpoint " + p.string() + ": " + what + ": " + std::strerror(err));
}

}  // namespace

StateFileInfo StateFile::write(const std::filesystem::path& path, const StateWriter& state) {
  const std::string image = state.bytes();
  const std::filesystem::path folder =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) osFail(path, "cannot create its folder", ec.value());
  const std::filesystem::path tmp = folder / ("." + path.filename().string() + ".tmp");
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) osFail(path, "cannot create " + tmp.filename().string(), errno);
  if (const int err = writeAll(fd, image); err != 0) {
    ::close(fd);
    ::unlink(tmp.c_str());
    osFail(path, "write failed", err);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    osFail(path, "sync failed", err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    osFail(path, "rename failed", err);
  }
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);  // EINVAL on some filesystems: the file itself is already synced
    ::close(dir);
  }
  StateFileInfo info;
  std::memcpy(&info.checksum, image.data() + image.size() - 8, 8);
  info.size_bytes = image.size();
  return info;
}

StateReader StateFile::read(const std::filesystem::path& path, std::string_view expectedTag,
                            std::uint64_t expectedStep,
                            std::optional<std::uint64_t> expectedChecksum) {
  std::ifstream in(path, std::ios::binary);
  if (!in) osFail(path, "cannot open", errno != 0 ? errno : ENOENT);
  std::ostringstream os;
  os << in.rdbuf();
  if (in.bad()) osFail(path, "read failed", errno != 0 ? errno : EIO);
  StateReader reader(os.str(), path.string(), expectedTag, expectedStep);
  if (expectedChecksum && *expectedChecksum != reader.checksum()) {
    reader.fail("not the file recorded in the checkpoint's manifest (checksum differs)");
  }
  return reader;
}

}  // namespace railcosim::core
