#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/dds/PeerDirectory.hpp"
#include "coupler_node/core/CheckpointStore.hpp"
#include "coupler_node/core/CouplerSettings.hpp"
#include "coupler_node/dds/CouplerRunOptions.hpp"
#include "coupler_node/dds/RunStats.hpp"

namespace railcosim::coupler::dds {

/// The run.json document of a run (docs/protocol.md §8): what was run (version, case, DDS,
/// scheme), its restarts, its checkpoints and, at the end, its state and statistics. Only builds
/// the text; the caller writes it. Call sequence: constructor (records the start time),
/// continueRun() on a restart, setStatus()/noteCheckpoint() during the run, then finish() or
/// failedRestart().
class RunManifest {
 public:
  RunManifest(const core::CouplerSettings& settings, const CouplerRunOptions& options);

  /// Restart from `restored`: keeps the restart history and first start time of the run being
  /// continued (`previous`, its run.json; discarded if it did not parse) and adds this restart.
  void continueRun(const nlohmann::json& previous, const core::CheckpointRecord& restored);
  void setStatus(const std::string& state) { doc_["status"] = state; }
  /// The error of a run that failed (a results write error).
  void setError(const std::string& error) { doc_["error"] = error; }
  /// The newest complete checkpoint (`files`: the entry CheckpointCoordinator::take returned).
  void noteCheckpoint(unsigned step, double time_s, const nlohmann::json& files);
  /// The final state: `state`, the statistics, the abort reason (if any) and the nodes seen.
  void finish(const std::string& state, const RunStats& stats, unsigned stepsPlanned, double wall_s,
              const std::string& abortReason, const std::vector<railcosim::dds::PeerInfo>& peers);
  /// A restart that failed before the nodes restored: the run.json of the continued run with
  /// this attempt added to its failed_restarts; null if that run.json was not a JSON object.
  nlohmann::json failedRestart(std::uint32_t fromStep, const std::string& error) const;

  std::string text() const { return doc_.dump(2); }

 private:
  nlohmann::json doc_;
  nlohmann::json previous_;  ///< run.json of the run a restart continues
  std::string runId_;
  double t_end_s_;
};

}  // namespace railcosim::coupler::dds
