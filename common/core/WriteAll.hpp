#pragma once

#include <string_view>

namespace railcosim::core {

/// Writes all of `bytes` to the open file descriptor `fd`, going on after short writes and
/// EINTR. Returns 0, or the errno of the write that failed (EIO for a write that wrote nothing).
/// The caller closes `fd` and removes what it wrote on failure.
int writeAll(int fd, std::string_view bytes);

}  // namespace railcosim::core
