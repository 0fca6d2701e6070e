#pragma once

#include <filesystem>
#include <string>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"
#include "openfoam_fluid_node/bridge/TimeFolderCheckpoint.hpp"

namespace railcosim::openfoam::bridge {

/// The records of the OpenFOAM node's state file that name its checkpoint time folder
/// (docs/restart.md): name, exact time, MPI ranks, digest and size over all ranks. Written by
/// RendezvousFluidModel, read by it and by openfoam_restart_point, which checks the folder
/// before the solver is started from it.
class TimeFolderRecords {
 public:
  static void put(core::StateWriter& out, const TimeFolderCheckpoint& folder);
  /// ok = true on return; throws CheckpointError (StateReader) on a wrong record.
  static TimeFolderCheckpoint get(core::StateReader& in);
  /// The time folder of each rank in the OpenFOAM case `caseDir`: <name> for one rank,
  /// processorK/<name> for several.
  static std::filesystem::path rankFolder(const std::filesystem::path& caseDir,
                                          const TimeFolderCheckpoint& folder, int rank);
  /// Checks the folders on disk against the record; throws CheckpointError naming the folder.
  static void verify(const std::filesystem::path& caseDir, const TimeFolderCheckpoint& folder,
                     const std::string& source);
};

}  // namespace railcosim::openfoam::bridge
