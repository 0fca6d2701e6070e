#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/core/StateFile.hpp"
#include "coupler_node/core/ChannelColumn.hpp"
#include "coupler_node/core/ResultsPositions.hpp"

namespace railcosim::coupler::core {

/// A node's state file of a checkpoint, as the node reported it.
struct NodeCheckpoint {
  std::string node;
  std::string role;
  std::string host;
  std::string file;  ///< path on the node's host
  std::uint64_t checksum = 0;
  std::uint64_t size_bytes = 0;
  double write_s = 0.0;
};

/// What the coupler records of a checkpoint besides the coupling scheme's state.
struct CheckpointRecord {
  std::uint32_t step = 0;  ///< the accepted step
  double time_s = 0.0;     ///< its end time
  std::uint64_t accepted = 0, iterations = 0, maxIterations = 0, notConverged = 0;
  ResultsPositions positions;
  std::vector<ChannelColumn> channels;
  std::vector<NodeCheckpoint> nodes;
};

/// The coupler's checkpoint files in <results>/checkpoints/coupler/step-NNNNNNNNN.state
/// (docs/restart.md §3). The coupler's file is written last, after every node confirmed its own:
/// it lists the nodes' files with their checksums and so marks the checkpoint complete; a
/// checkpoint without it (the coupler died while the nodes saved) does not exist.
class CheckpointStore {
 public:
  CheckpointStore(std::filesystem::path resultsDir, std::string tag, int keep);

  /// Writes the coupler's file of a checkpoint (record, then `state` writes the scheme's records)
  /// and deletes the files of complete checkpoints beyond `keep`. Throws CheckpointError.
  railcosim::core::StateFileInfo write(
      const CheckpointRecord& record,
      const std::function<void(railcosim::core::StateWriter&)>& state);
  /// Steps of the coupler files on disk written by runs of this case (their header's case tag),
  /// newest first (not yet checked). Pruning and keepFrom() count only these.
  std::vector<std::uint32_t> steps() const;
  /// Steps of every coupler file on disk, of any case, newest first.
  std::vector<std::uint32_t> allSteps() const;
  /// Deletes every coupler file (a run that is not a restart: the folder's checkpoints of an
  /// earlier run would mix with its own).
  void clear();
  /// Reads and checks the file of `step` into `record`; the returned reader stands at the scheme's
  /// records. Throws CheckpointError (one line naming the file).
  railcosim::core::StateReader open(std::uint32_t step, CheckpointRecord& record) const;
  /// Deletes the coupler files of steps after `step`.
  void removeAfter(std::uint32_t step);
  /// The oldest step kept: the nodes may delete their files of earlier steps.
  std::uint32_t keepFrom() const;
  std::filesystem::path path(std::uint32_t step) const;
  const std::string& tag() const { return tag_; }

 private:
  std::filesystem::path dir_;
  std::string tag_;
  int keep_;
};

}  // namespace railcosim::coupler::core
