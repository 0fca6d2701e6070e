#include "coupler_node/core/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

#include "coupler_node/core/CheckedAppendFile.hpp"
#include "coupler_node/core/ResultsWriteError.hpp"

namespace railcosim::coupler::core {

void writeAtomically(const std::filesystem::path& target, std::string_view text) {
  const std::filesystem::path folder =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  const std::filesystem::path tmp = folder / ("." + target.filename().string() + ".tmp");
  try {
    CheckedAppendFile out(tmp);
    out.append(text);
    out.close();
  } catch (const ResultsWriteError& e) {
    ::unlink(tmp.c_str());
    throw ResultsWriteError(target, e.errnum());
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw ResultsWriteError(target, err, " (renaming " + tmp.filename().string() + " over it)");
  }
  // The rename itself is durable once the folder is synced; a folder that cannot be synced
  // (EINVAL on some filesystems) is no loss of data.
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    const int rc = ::fsync(dir);
    const int err = errno;
    ::close(dir);
    if (rc != 0 && err != EINVAL) throw ResultsWriteError(target, err, " (syncing its folder)");
  }
}

}  // namespace railcosim::coupler::core
