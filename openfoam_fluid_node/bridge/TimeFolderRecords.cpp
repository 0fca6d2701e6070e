#include "openfoam_fluid_node/bridge/TimeFolderRecords.hpp"

#include <vector>

#include "common/core/CheckpointError.hpp"
#include "openfoam_fluid_node/bridge/FolderDigest.hpp"

namespace railcosim::openfoam::bridge {

void TimeFolderRecords::put(core::StateWriter& out, const TimeFolderCheckpoint& folder) {
  out.putText("openfoam.time_name", folder.timeName);
  out.put("openfoam.time_s", folder.time_s);
  out.putInteger("openfoam.ranks", folder.ranks);
  out.putInteger("openfoam.folder_digest", static_cast<std::int64_t>(folder.digest));
  out.putInteger("openfoam.folder_bytes", static_cast<std::int64_t>(folder.bytes));
}

TimeFolderCheckpoint TimeFolderRecords::get(core::StateReader& in) {
  TimeFolderCheckpoint f;
  f.timeName = in.text("openfoam.time_name");
  f.time_s = in.number("openfoam.time_s");
  const std::int64_t ranks = in.integer("openfoam.ranks");
  f.digest = static_cast<std::uint64_t>(in.integer("openfoam.folder_digest"));
  f.bytes = static_cast<std::uint64_t>(in.integer("openfoam.folder_bytes"));
  if (ranks < 1 || ranks > 1000000 || f.timeName.empty() ||
      f.timeName.find('/') != std::string::npos || f.timeName[0] == '.') {
    in.fail("malformed time folder record (" + f.timeName + ", " + std::to_string(ranks) +
            " ranks)");
  }
  f.ranks = static_cast<int>(ranks);
  f.ok = true;
  return f;
}

std::filesystem::path TimeFolderRecords::rankFolder(const std::filesystem::path& caseDir,
                                                    const TimeFolderCheckpoint& folder, int rank) {
  if (folder.ranks == 1) return caseDir / folder.timeName;
  return caseDir / ("processor" + std::to_string(rank)) / folder.timeName;
}

void TimeFolderRecords::verify(const std::filesystem::path& caseDir,
                               const TimeFolderCheckpoint& folder, const std::string& source) {
  std::vector<FolderDigest> ranks;
  for (int r = 0; r < folder.ranks; ++r) {
    const auto dir = rankFolder(caseDir, folder, r);
    try {
      ranks.push_back(FolderDigest::of(dir.string(), false));
    } catch (const std::exception& e) {
      throw core::CheckpointError("checkpoint " + source + ": time folder " + dir.string() + ": " +
                                  e.what());
    }
  }
  const FolderDigest all = FolderDigest::combine(ranks);
  if (all.digest != folder.digest || all.bytes != folder.bytes) {
    throw core::CheckpointError(
        "checkpoint " + source + ": time folder " + rankFolder(caseDir, folder, 0).string() +
        (folder.ranks > 1 ? " (and the other ranks')" : "") + " is not the one the checkpoint " +
        "wrote (" + std::to_string(all.bytes) + " bytes, " + std::to_string(folder.bytes) +
        " written; digest mismatch): a file is truncated, damaged, missing or extra");
  }
}

}  // namespace railcosim::openfoam::bridge
