#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"

namespace railcosim::core {

/// What a written checkpoint file is: reported to the coupler, which records it in the manifest.
struct StateFileInfo {
  std::uint64_t checksum = 0;  ///< StateReader::checksum() of the file
  std::uint64_t size_bytes = 0;
};

/// Checkpoint files on disk (docs/restart.md §3).
class StateFile {
 public:
  /// Writes the image atomically: a hidden temporary file in the same folder (created if
  /// missing), fsynced, renamed over `path`, folder fsynced. Throws CheckpointError naming the
  /// file and the OS error; `path` then keeps its old content (if any).
  static StateFileInfo write(const std::filesystem::path& path, const StateWriter& state);
  /// Reads and checks a file (StateReader's checks); with expectedChecksum, the file must be the
  /// one the coupler recorded. Throws CheckpointError.
  static StateReader read(const std::filesystem::path& path, std::string_view expectedTag,
                          std::uint64_t expectedStep,
                          std::optional<std::uint64_t> expectedChecksum = std::nullopt);
};

}  // namespace railcosim::core
