#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "Railcosim.h"
#include "common/core/StateReader.hpp"
#include "common/dds/Inbox.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/PeerDirectory.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/TrustedSenders.hpp"
#include "coupler_node/core/CheckpointStore.hpp"
#include "coupler_node/core/CouplerSettings.hpp"
#include "coupler_node/dds/DdsCouplingTransport.hpp"

namespace railcosim::coupler::dds {

/// The coupler's side of checkpoints and restarts (docs/restart.md §2, §4). take() sends
/// CHECKPOINT for an accepted step, collects every node's CheckpointReport (each within
/// run.timeouts.sample_s) and then writes the coupler's own file (CheckpointStore), which makes
/// the checkpoint complete; a node that could not save is logged and the checkpoint does not
/// count, a node that never answers ends the checkpoints of the run. select() finds the
/// checkpoint a restart goes on from. Reports are read only from the bound nodes (`trust`).
/// Call sequence: constructor; select() on a restart; due() / take() after every accepted step
/// whose results are written and synced.
class CheckpointCoordinator {
 public:
  CheckpointCoordinator(railcosim::dds::Participant& participant, railcosim::dds::Inbox& inbox,
                        railcosim::dds::TrustedSenders& trust,
                        const core::CouplerSettings& settings,
                        const std::filesystem::path& outputDir, const std::string& tag);

  /// Restart: the newest checkpoint that passes its checks (a refused one is logged in one line
  /// and the previous one tried), or exactly that of `fromStep`. The checks include that the
  /// results CSV files still hold every row the checkpoint counted. Fills `record`; the reader
  /// stands at the coupling scheme's records. Throws CaseRejected (nothing to go on from, or the
  /// checkpoint is not before run.t_end_s).
  railcosim::core::StateReader select(std::optional<std::uint32_t> fromStep,
                                      core::CheckpointRecord& record) const;
  /// A run that is not a restart: deletes the coupler files of earlier runs in the folder
  /// (--force), which would be pruned against or restarted from as if they were this run's.
  void clear();
  /// Restart, after the results were cut back to the restored step: deletes the coupler files of
  /// later checkpoints (their rows are gone; the continued run writes its own).
  void dropAfter(std::uint32_t step);
  /// Whether accepted step `step` (of `steps`) gets a checkpoint: every interval and the last.
  bool due(unsigned step, unsigned steps) const;
  /// Takes the checkpoint of `record.step` (record: time, statistics, results positions and
  /// channels; the nodes' files are added); `state` writes the coupling scheme's records. Returns
  /// the run.json entry of the complete checkpoint (files, sizes), or null if it did not complete.
  nlohmann::json take(core::CheckpointRecord record, DdsCouplingTransport& transport,
                      railcosim::dds::PeerDirectory& peers, const RunNodes& nodes,
                      const std::function<void(railcosim::core::StateWriter&)>& state);

 private:
  /// Empty if the results files hold every row `record` counted, else the line saying which not.
  std::string missingRows(const core::CheckpointRecord& record) const;

  railcosim::dds::Inbox& inbox_;
  const core::CouplerSettings& settings_;
  std::filesystem::path outputDir_;
  core::CheckpointStore store_;
  railcosim::dds::Reader<msg::CheckpointReport> reports_;
  bool on_;  ///< checkpoints in this run (off after a node never answered)
};

}  // namespace railcosim::coupler::dds
