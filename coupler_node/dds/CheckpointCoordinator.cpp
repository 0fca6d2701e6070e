#include "coupler_node/dds/CheckpointCoordinator.hpp"

#include <chrono>

#include <spdlog/spdlog.h>

#include "common/core/CheckpointError.hpp"
#include "common/dds/TopicKind.hpp"
#include "common/dds/TopicNames.hpp"
#include "coupler_node/core/CouplingError.hpp"

namespace railcosim::coupler::dds {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

CheckpointCoordinator::CheckpointCoordinator(railcosim::dds::Participant& participant,
                                             railcosim::dds::Inbox& inbox,
                                             railcosim::dds::TrustedSenders& trust,
                                             const core::CouplerSettings& settings,
                                             const std::filesystem::path& outputDir,
                                             const std::string& tag)
    : inbox_(inbox),
      settings_(settings),
      outputDir_(outputDir),
      store_(outputDir, tag, settings.checkpoint.keep),
      reports_(participant, railcosim::dds::topic::kCheckpoint, railcosim::dds::TopicKind::Data,
               inbox, {},
               [&trust](const msg::CheckpointReport&,
                        const railcosim::dds::TrustedSenders::Guid& w) { return trust.admits(w); }),
      on_(settings.checkpoint.everySteps > 0) {}

railcosim::core::StateReader CheckpointCoordinator::select(std::optional<std::uint32_t> fromStep,
                                                           core::CheckpointRecord& record) const {
  // Every file, so that one of another case is refused with its line (it is never pruned).
  std::vector<std::uint32_t> candidates = store_.allSteps();
  if (fromStep) candidates = {*fromStep};
  if (candidates.empty()) {
    throw core::CaseRejected(
        "--restart " + outputDir_.string() +
        ": no checkpoint in checkpoints/coupler/ (was coupling.checkpoint set?)");
  }
  std::optional<railcosim::core::StateReader> found;
  for (const auto step : candidates) {
    try {
      railcosim::core::StateReader in = store_.open(step, record);
      // The results files must still hold every row the checkpoint counted.
      const std::string shortFile = missingRows(record);
      if (!shortFile.empty()) {
        if (fromStep) throw core::CaseRejected(shortFile);
        spdlog::warn("refused {}; trying the previous checkpoint", shortFile);
        continue;
      }
      found.emplace(std::move(in));
      break;
    } catch (const railcosim::core::CheckpointError& e) {
      if (fromStep) throw core::CaseRejected(e.what());
      spdlog::warn("refused {}; trying the previous checkpoint", e.what());
    }
  }
  if (!found) {
    throw core::CaseRejected("--restart " + outputDir_.string() +
                             ": no complete, undamaged checkpoint of this case");
  }
  if (record.step + 1 >= settings_.steps()) {
    throw core::CaseRejected(
        "--restart: the checkpoint of step " + std::to_string(record.step) +
        " (t = " + std::to_string(record.time_s) +
        " s) is at or beyond run.t_end_s = " + std::to_string(settings_.t_end_s) +
        " s; extend the run with --set run.t_end_s=<later time>");
  }
  return std::move(*found);
}

std::string CheckpointCoordinator::missingRows(const core::CheckpointRecord& record) const {
  for (const auto& [file, bytes] :
       {std::pair<const char*, std::uint64_t>{"timeseries.csv", record.positions.timeseries},
        {"iterations.csv", record.positions.iterations},
        {"residuals.csv", record.positions.residuals}}) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(outputDir_ / file, ec);
    if (ec || size < bytes) {
      return "--restart: " + (outputDir_ / file).string() + " has " +
             (ec ? std::string("no data (") + ec.message() + ")"
                 : std::to_string(size) + " bytes") +
             ", the checkpoint of step " + std::to_string(record.step) + " recorded " +
             std::to_string(bytes) + ": rows of the run are missing, it cannot be continued";
    }
  }
  return {};
}

void CheckpointCoordinator::clear() {
  store_.clear();
}

void CheckpointCoordinator::dropAfter(std::uint32_t step) {
  store_.removeAfter(step);
}

bool CheckpointCoordinator::due(unsigned step, unsigned steps) const {
  const auto every = settings_.checkpoint.everySteps;
  return on_ && every > 0 && ((step + 1) % every == 0 || step + 1 == steps);
}

nlohmann::json CheckpointCoordinator::take(
    core::CheckpointRecord rec, DdsCouplingTransport& transport,
    railcosim::dds::PeerDirectory& peers, const RunNodes& nodes,
    const std::function<void(railcosim::core::StateWriter&)>& state) {
  const auto t0 = Clock::now();
  const std::uint32_t n = rec.step;
  reports_.discard([](const msg::CheckpointReport&) { return true; });
  // With no complete checkpoint (of this case) yet, the nodes' older files belong to none that
  // could be restarted from: they may go (else a node that saves beside one that cannot piles
  // up a file per checkpoint).
  const std::uint32_t keepFrom = store_.steps().empty() ? n : store_.keepFrom();
  transport.sendControl(msg::CHECKPOINT, n, rec.time_s, {}, keepFrom);
  std::string missing;
  for (const auto& name : nodes.all()) {
    const auto match = [&](const msg::CheckpointReport& m) {
      return m.node().to_string() == name && m.header().step() == n;
    };
    const auto until = Clock::now() + std::chrono::milliseconds(
                                          static_cast<long>(settings_.timeouts.sample_s * 1e3));
    std::optional<msg::CheckpointReport> got;
    while (!(got = reports_.takeFirst(match)) && Clock::now() < until) {
      inbox_.waitUntil(Clock::now() + std::chrono::milliseconds(100),
                       [&] { return reports_.any(match); });
      transport.checkNodes();
    }
    if (!got) {
      missing = "node '" + name + "' did not answer within run.timeouts.sample_s";
      on_ = false;  // a node without checkpoints: do not wait for it again
      break;
    }
    if (!got->ok()) {
      missing = "node '" + name + "': " + got->message().to_string();
      break;
    }
    core::NodeCheckpoint nc;
    nc.node = name;
    nc.role = name == nodes.fluid ? "fluid" : "dynamics";
    for (const auto& p : peers.peers()) {
      if (p.node == name) nc.host = p.host;
    }
    nc.file = got->file().to_string();
    nc.checksum = got->checksum();
    nc.size_bytes = got->size_bytes();
    nc.write_s = got->write_s();
    rec.nodes.push_back(nc);
  }
  if (!missing.empty()) {
    spdlog::warn("checkpoint of step {} not complete ({}); the previous complete one stays{}", n,
                 missing, on_ ? "" : "; no further checkpoints in this run");
    return nullptr;
  }
  try {
    const auto tw = Clock::now();
    const auto info = store_.write(rec, state);
    const double ownWrite_s = seconds(Clock::now() - tw);
    std::string sizes;
    nlohmann::json files = nlohmann::json::array();
    files.push_back(
        {{"node", "coupler"}, {"file", store_.path(n).string()}, {"size_bytes", info.size_bytes}});
    for (const auto& nc : rec.nodes) {
      sizes += ", " + nc.node + " " + std::to_string(nc.size_bytes) + " B in " +
               std::to_string(nc.write_s) + " s";
      files.push_back(
          {{"node", nc.node}, {"host", nc.host}, {"file", nc.file}, {"size_bytes", nc.size_bytes}});
    }
    spdlog::info(
        "checkpoint of step {} (t = {} s) complete in {:.6f} s: coupler {} B in {:.6f} s{}", n,
        rec.time_s, seconds(Clock::now() - t0), info.size_bytes, ownWrite_s, sizes);
    return {{"step", n}, {"time_s", rec.time_s}, {"files", files}};
  } catch (const railcosim::core::CheckpointError& e) {
    spdlog::warn("checkpoint of step {} not complete ({}); the previous complete one stays", n,
                 e.what());
    return nullptr;
  }
}

}  // namespace railcosim::coupler::dds
