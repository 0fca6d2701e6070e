#pragma once

#include <cstdint>
#include <filesystem>

namespace railcosim::coupler::core {

/// Disk space held back for the last words of a run. The constructor allocates a hidden file of
/// `bytes` (posix_fallocate, else written zeros) and throws ResultsWriteError if it cannot;
/// release() deletes it. A run whose disk fills up releases the reserve before it writes its
/// final run.json, so that file still fits and says what happened (docs/protocol.md §8).
class SpaceReserve {
 public:
  SpaceReserve(std::filesystem::path path, std::uint64_t bytes);
  /// Releases the reserve if still held.
  ~SpaceReserve();
  SpaceReserve(const SpaceReserve&) = delete;
  SpaceReserve& operator=(const SpaceReserve&) = delete;

  /// Deletes the reserve file (idempotent); never throws.
  void release() noexcept;
  bool held() const { return held_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  bool held_ = false;
};

}  // namespace railcosim::coupler::core
