#include "openfoam_fluid_node/restart/RestartPoint.hpp"

#include <cstdio>
#include <optional>
#include <stdexcept>

#include "Railcosim.h"
#include "common/core/StateFile.hpp"
#include "common/dds/Inbox.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/TopicNames.hpp"
#include "openfoam_fluid_node/bridge/TimeFolderRecords.hpp"

namespace railcosim::openfoam::restart {

RestartPoint::Result RestartPoint::find() const {
  Result out;
  dds::Participant participant(options_.dds, options_.nodeName + "-restart-point");
  dds::Inbox inbox;
  dds::Reader<msg::CaseDescription> cases(participant, dds::topic::kCase, dds::TopicKind::Case,
                                          inbox);
  const auto deadline = std::chrono::steady_clock::now() + options_.timeout;
  std::optional<msg::CaseDescription> c;
  while (!c && std::chrono::steady_clock::now() < deadline) {
    inbox.waitUntil(
        std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(200)),
        [&] { return cases.queued() > 0; });
    if (auto r = cases.takeNextReceived()) c = std::move(r->sample);
  }
  if (!c) {
    throw std::runtime_error("no case received on " + std::string(dds::topic::kCase) + " within " +
                             std::to_string(options_.timeout.count() / 1000) +
                             " s: is coupler_node running with run id '" + options_.dds.runId +
                             "' on domain " + std::to_string(options_.dds.domainId) + "?");
  }
  out.restart = c->restart();
  if (!out.restart) return out;
  const std::uint32_t step = c->restart_step();
  out.step = step;
  std::optional<std::uint64_t> checksum;
  for (const auto& f : c->checkpoint_files()) {
    if (f.node().to_string() == options_.nodeName) checksum = f.checksum();
  }
  if (!checksum) {
    out.error = "the checkpoint of step " + std::to_string(step) +
                " holds no state of a node named '" + options_.nodeName +
                "' (restart the nodes under the names of the first run)";
    return out;
  }
  char name[32];
  std::snprintf(name, sizeof name, "step-%09u.state", static_cast<unsigned>(step));
  const auto path = options_.checkpointDir / options_.nodeName / name;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    core::StateReader state =
        core::StateFile::read(path, c->checkpoint_tag().to_string(), step, checksum);
    const bridge::TimeFolderCheckpoint folder = bridge::TimeFolderRecords::get(state);
    bridge::TimeFolderRecords::verify(options_.foamCase, folder, path.string());
    out.timeName = folder.timeName;
    out.check_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace railcosim::openfoam::restart
