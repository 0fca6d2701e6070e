#pragma once

// Compiled by wmake as well (C++11 there): plain standard types only.
#include <cstdint>
#include <string>
#include <vector>

namespace railcosim {
namespace openfoam {
namespace bridge {

/// A checksum over a folder tree (one OpenFOAM time folder of one MPI rank): 64-bit FNV-1a
/// over every regular file's path relative to the folder, its size and its bytes, files in
/// sorted path order. It detects a truncated, damaged, missing or extra file (docs/restart.md;
/// not a defence against deliberate forgery).
struct FolderDigest {
  std::uint64_t digest = 0;
  std::uint64_t bytes = 0;  ///< sum of the file sizes
  std::uint64_t files = 0;

  /// Reads the whole folder; with sync, every file and folder is fsynced too (the checkpoint is
  /// confirmed only once it is on disk). Throws std::runtime_error naming the path.
  static FolderDigest of(const std::string& folder, bool sync);
  /// The digest of several ranks' folders, in rank order (what the node records).
  static FolderDigest combine(const std::vector<FolderDigest>& ranks);
};

}  // namespace bridge
}  // namespace openfoam
}  // namespace railcosim
