#pragma once

// Compiled by wmake as well (C++11 there): plain standard types only.
#include <cstdint>
#include <string>

namespace railcosim {
namespace openfoam {
namespace bridge {

/// What the OpenFOAM side wrote for a checkpoint (or found at a restart): the time folder of
/// the accepted time on every MPI rank, its digest over all ranks (FolderDigest::combine), and
/// the exact time. ok = false with a one-line error when it could not be written.
struct TimeFolderCheckpoint {
  bool ok = false;
  std::string error;
  std::string timeName;  ///< the time folder's name (OpenFOAM's timeName())
  double time_s = 0.0;   ///< [s] the exact time value (the folder's name is rounded)
  int ranks = 1;         ///< MPI ranks (processorK/<timeName> for ranks > 1)
  std::uint64_t digest = 0;
  std::uint64_t bytes = 0;
};

}  // namespace bridge
}  // namespace openfoam
}  // namespace railcosim
