#include "coupler_node/dds/RunManifest.hpp"

#include <ctime>

#include "Railcosim.h"
#include "common/dds/MessageConversion.hpp"

#ifndef RAILCOSIM_VERSION
#define RAILCOSIM_VERSION "0.0.0"
#endif
#ifndef RAILCOSIM_GIT
#define RAILCOSIM_GIT "unknown"
#endif

namespace railcosim::coupler::dds {
namespace {

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

RunManifest::RunManifest(const core::CouplerSettings& settings, const CouplerRunOptions& options)
    : runId_(options.dds.runId), t_end_s_(settings.t_end_s) {
  doc_["railcosim_version"] = RAILCOSIM_VERSION;
  doc_["git"] = RAILCOSIM_GIT;
  doc_["schema_version"] = msg::SCHEMA_VERSION;
  doc_["run_id"] = runId_;
  doc_["case_file"] = options.caseFile;
  doc_["case_path"] = options.casePath;
  doc_["overrides"] = options.overrides;
  doc_["case_hash"] = options.checkpointTag;
  doc_["domain"] = options.dds.domainId;
  doc_["transport"] = railcosim::dds::toString(options.dds.transport);
  doc_["security"] = options.dds.securityDir.empty() ? "none" : "DDS-Security";
  doc_["mode"] = core::toString(settings.mode);
  doc_["scheme"] = core::toString(settings.scheme);
  doc_["acceleration"] = core::toString(settings.acceleration.kind);
  doc_["predictor"] = core::toString(settings.predictor);
  doc_["dt_s"] = settings.dt_s;
  doc_["t_end_s"] = settings.t_end_s;
  doc_["bodies"] = settings.bodies;
  doc_["started_utc"] = utcNow();
}

void RunManifest::continueRun(const nlohmann::json& previous,
                              const core::CheckpointRecord& restored) {
  const auto& old = previous;
  previous_ = old;
  nlohmann::json restarts = nlohmann::json::array();
  if (old.is_object() && old.contains("restarts") && old["restarts"].is_array()) {
    restarts = old["restarts"];
  }
  if (old.is_object() && old.contains("started_utc")) {
    doc_["first_started_utc"] = old.value("first_started_utc", old["started_utc"]);
  }
  restarts.push_back({{"from_step", restored.step},
                      {"from_time_s", restored.time_s},
                      {"started_utc", doc_["started_utc"]},
                      {"t_end_s", t_end_s_},
                      {"run_id", runId_}});
  doc_["restarts"] = restarts;
}

void RunManifest::noteCheckpoint(unsigned step, double time_s, const nlohmann::json& files) {
  doc_["last_checkpoint_step"] = step;
  doc_["last_checkpoint_time_s"] = time_s;
  doc_["last_checkpoint_files"] = files;
}

void RunManifest::finish(const std::string& state, const RunStats& stats, unsigned stepsPlanned,
                         double wall_s, const std::string& abortReason,
                         const std::vector<railcosim::dds::PeerInfo>& peers) {
  doc_["status"] = state;
  doc_["finished_utc"] = utcNow();
  doc_["steps_accepted"] = stats.accepted;
  doc_["steps_planned"] = stepsPlanned;
  doc_["last_time_s"] = stats.lastTime_s;
  doc_["mean_iterations"] = stats.meanIterations();
  doc_["max_iterations_used"] = stats.maxIterations;
  doc_["steps_not_converged"] = stats.notConverged;
  doc_["wall_time_s"] = wall_s;
  if (!abortReason.empty()) doc_["abort_reason"] = abortReason;
  nlohmann::json n = nlohmann::json::array();
  for (const auto& p : peers) {
    n.push_back({{"name", p.node},
                 {"role", railcosim::dds::toString(p.role)},
                 {"host", p.host},
                 {"pid", p.pid},
                 {"state", railcosim::dds::toString(p.state)}});
  }
  doc_["nodes"] = n;
}

nlohmann::json RunManifest::failedRestart(std::uint32_t fromStep, const std::string& error) const {
  if (!previous_.is_object()) return nullptr;
  nlohmann::json kept = previous_;
  if (!kept["failed_restarts"].is_array()) kept["failed_restarts"] = nlohmann::json::array();
  kept["failed_restarts"].push_back({{"started_utc", doc_["started_utc"]},
                                     {"from_step", fromStep},
                                     {"run_id", runId_},
                                     {"error", error}});
  return kept;
}

}  // namespace railcosim::coupler::dds
