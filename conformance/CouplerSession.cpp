#include "conformance/CouplerSession.hpp"

#include <cmath>

#include "common/dds/TopicNames.hpp"

namespace railcosim::conformance {

namespace {
bool isInitial(const msg::SampleHeader& h) {
  return h.iteration() == msg::INITIAL_ITERATION;
}
}  // namespace

CouplerSession::CouplerSession(const SessionSetup& setup) : setup_(setup) {
  participant_ = std::make_unique<dds::Participant>(setup_.dds, "coupler");
  status_ = std::make_unique<dds::StatusPublisher>(*participant_, "coupler", msg::ROLE_COUPLER);
  statusReader_ = std::make_unique<dds::Reader<msg::NodeStatus>>(*participant_, dds::topic::kStatus,
                                                                 dds::TopicKind::Status, inbox_);
  kinematics_ = std::make_unique<dds::Reader<msg::BodyKinematics>>(
      *participant_, dds::topic::kKinematicsSolved, dds::TopicKind::Data, inbox_);
  catalog_ = std::make_unique<dds::Reader<msg::ChannelCatalog>>(
      *participant_, dds::topic::kChannelCatalog, dds::TopicKind::Durable, inbox_);
  channels_ = std::make_unique<dds::Reader<msg::ChannelSample>>(
      *participant_, dds::topic::kChannels, dds::TopicKind::Data, inbox_);
  checkpoints_ = std::make_unique<dds::Reader<msg::CheckpointReport>>(
      *participant_, dds::topic::kCheckpoint, dds::TopicKind::Data, inbox_);
  case_ = std::make_unique<dds::Writer<msg::CaseDescription>>(*participant_, dds::topic::kCase,
                                                              dds::TopicKind::Case);
  control_ = std::make_unique<dds::Writer<msg::StepControl>>(*participant_, dds::topic::kControl,
                                                             dds::TopicKind::Control);
  loads_ = std::make_unique<dds::Writer<msg::AeroLoads>>(*participant_, dds::topic::kLoadsApplied,
                                                         dds::TopicKind::Data);
  status_->set(msg::STATE_WAITING, "conformance driver: waiting for the node under test");
  msg::CaseDescription c;
  c.header(header(0, 0, 0.0));
  c.schema_version(msg::SCHEMA_VERSION);
  c.case_name(setup_.caseName.substr(0, 255));
  c.yaml_text(setup_.caseText);
  c.checkpoint_tag("conformance");
  c.restart(setup_.restart);
  c.restart_step(setup_.restartStep);
  if (setup_.restart) {
    msg::CheckpointFile f;
    f.node("dynamics");
    f.checksum(setup_.restartChecksum);
    c.checkpoint_files().push_back(f);
  }
  case_->write(c);
  const std::string transport = setup_.dds.transport == dds::Transport::SharedMemory ? "shm"
                                : setup_.dds.transport == dds::Transport::Udp        ? "udp"
                                                                                     : "ds";
  std::string cmd = (setup_.checkpointDir.empty()
                         ? std::string()
                         : "env RAILCOSIM_CHECKPOINT_DIR='" + setup_.checkpointDir + "' ") +
                    setup_.nodeCommand + " --run-id " + setup_.dds.runId + " --domain " +
                    std::to_string(setup_.dds.domainId) + " --transport " + transport +
                    " --name dynamics";
  if (setup_.dds.transport == dds::Transport::DiscoveryServer) {
    cmd += " --discovery-server " + setup_.dds.discoveryServer;
  }
  if (!setup_.dds.securityDir.empty()) cmd += " --security '" + setup_.dds.securityDir + "'";
  child_ = std::make_unique<ChildProcess>(cmd, setup_.logFile);
}

CouplerSession::~CouplerSession() {
  child_->stop();
}

msg::SampleHeader CouplerSession::header(std::uint32_t step, std::uint32_t iteration,
                                         double time_s) const {
  msg::SampleHeader h;
  h.run_id(setup_.dds.runId);
  h.step(step);
  h.iteration(iteration);
  h.time_s(time_s);
  return h;
}

void CouplerSession::pump() {
  for (auto& s : statusReader_->takeAll()) {
    if (s.role() != msg::ROLE_DYNAMICS) continue;
    history_.push_back({Clock::now(), s.state(), s.message().to_string(), s.heartbeat()});
  }
  for (auto& k : kinematics_->takeAll()) {
    if (isInitial(k.header())) {
      initial_ = k;
      continue;
    }
    const auto key = std::make_pair(k.header().step(), k.header().iteration());
    ++answerCounts_[key];
    answers_.emplace(key, k);
  }
  for (auto& c : catalog_->takeAll()) {
    catalogSeen_ = true;
    catalogSize_ = c.channels().size();
  }
  for (auto& c : channels_->takeAll()) {
    if (isInitial(c.header()))
      initialChannels_ = c;
    else
      channelSamples_.emplace(c.header().step(), c);
  }
}

template <class Pred>
bool CouplerSession::pumpUntil(Clock::time_point deadline, Pred pred) {
  for (;;) {
    pump();
    if (pred()) return true;
    if (Clock::now() >= deadline) return false;
    inbox_.waitUntil(std::min(deadline, Clock::now() + std::chrono::milliseconds(50)),
                     [&] { return false; });
  }
}

std::optional<double> CouplerSession::awaitJoin(std::chrono::milliseconds timeout) {
  const auto t0 = Clock::now();
  if (!pumpUntil(t0 + timeout, [&] { return !history_.empty(); })) return std::nullopt;
  return std::chrono::duration<double>(history_.front().at - t0).count();
}

msg::NodeState CouplerSession::awaitReady(std::chrono::milliseconds timeout) {
  pumpUntil(Clock::now() + timeout, [&] {
    return !history_.empty() &&
           (history_.back().state == msg::STATE_READY || history_.back().state == msg::STATE_ERROR);
  });
  return history_.empty() ? msg::STATE_STARTING : history_.back().state;
}

std::string CouplerSession::checkInitialState(std::chrono::milliseconds timeout) {
  pumpUntil(Clock::now() + timeout, [&] { return catalogSeen_ && initial_ && initialChannels_; });
  if (!catalogSeen_) return "no ChannelCatalog on railcosim/channels/catalog";
  if (!initial_) return "no initial BodyKinematics (iteration INITIAL_ITERATION)";
  if (!initialChannels_) return "no initial ChannelSample (iteration INITIAL_ITERATION)";
  if (initial_->bodies().size() != setup_.bodies) {
    return "initial kinematics lists " + std::to_string(initial_->bodies().size()) +
           " bodies, the case has " + std::to_string(setup_.bodies);
  }
  for (std::size_t i = 0; i < initial_->bodies().size(); ++i) {
    if (initial_->bodies()[i].body() != i) return "initial kinematics: bodies out of order";
  }
  if (initialChannels_->values().size() != catalogSize_) {
    return "initial channels: " + std::to_string(initialChannels_->values().size()) +
           " values, the catalog declares " + std::to_string(catalogSize_);
  }
  return {};
}

void CouplerSession::sendInitialLoads() {
  msg::AeroLoads l = makeLoads(0, msg::INITIAL_ITERATION, 0.0, 0);
  for (auto& b : l.bodies()) {
    b.force() = {0.0, 0.0, 0.0};
    b.moment() = {0.0, 0.0, 0.0};
  }
  loads_->write(l);
}

void CouplerSession::beginStep(std::uint32_t step, double dt) {
  status_->set(msg::STATE_RUNNING, "running");
  msg::StepControl c;
  c.header(header(step, 0, step * dt));
  c.dt_s(dt);
  c.action(msg::BEGIN_STEP);
  control_->write(c);
}

void CouplerSession::sendLoads(const msg::AeroLoads& loads) {
  loads_->write(loads);
}

void CouplerSession::acceptStep(std::uint32_t step, double dt) {
  msg::StepControl c;
  c.header(header(step, 0, (step + 1) * dt));
  c.dt_s(dt);
  c.action(msg::ACCEPT_STEP);
  control_->write(c);
}

void CouplerSession::finish(std::uint32_t steps, double time_s) {
  msg::StepControl c;
  c.header(header(steps, 0, time_s));  // FINISH carries the number of steps accepted
  c.action(msg::FINISH);
  control_->write(c);
  status_->set(msg::STATE_FINISHED, "finished");
}

void CouplerSession::abort(const std::string& reason) {
  msg::StepControl c;
  c.header(header(0, 0, 0.0));
  c.action(msg::ABORT);
  c.reason(reason);
  control_->write(c);
  status_->set(msg::STATE_ABORTED, reason);
}

msg::AeroLoads CouplerSession::makeLoads(std::uint32_t step, std::uint32_t iteration, double time_s,
                                         int variant) const {
  msg::AeroLoads l;
  l.header(header(step, iteration, time_s));
  for (std::size_t b = 0; b < setup_.bodies; ++b) {
    msg::BodyLoad bl;
    bl.body(static_cast<uint32_t>(b));
    const double s = static_cast<double>(step), v = static_cast<double>(variant);
    bl.force() = {-1000.0, 500.0 * std::sin(s + b) + 200.0 * v, -8000.0 - 100.0 * s - 500.0 * v};
    bl.moment() = {200.0 + 50.0 * v, 1000.0 * std::cos(s), 100.0 * static_cast<double>(b)};
    l.bodies().push_back(bl);
  }
  return l;
}

std::optional<msg::BodyKinematics> CouplerSession::awaitAnswer(std::uint32_t step,
                                                               std::uint32_t iteration,
                                                               std::chrono::milliseconds timeout) {
  const auto key = std::make_pair(step, iteration);
  if (!pumpUntil(Clock::now() + timeout, [&] { return answers_.count(key) != 0; })) {
    return std::nullopt;
  }
  return answers_.at(key);
}

std::optional<msg::ChannelSample> CouplerSession::awaitChannels(std::uint32_t step,
                                                                std::chrono::milliseconds timeout) {
  if (!pumpUntil(Clock::now() + timeout, [&] { return channelSamples_.count(step) != 0; })) {
    return std::nullopt;
  }
  return channelSamples_.at(step);
}

std::optional<StatusSeen> CouplerSession::awaitState(msg::NodeState state,
                                                     std::chrono::milliseconds timeout) {
  std::optional<StatusSeen> found;
  pumpUntil(Clock::now() + timeout, [&] {
    for (const auto& s : history_) {
      if (s.state == state) {
        found = s;
        return true;
      }
    }
    return false;
  });
  return found;
}

void CouplerSession::listen(std::chrono::milliseconds duration) {
  pumpUntil(Clock::now() + duration, [] { return false; });
}

std::optional<ChildExit> CouplerSession::awaitExit(std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  std::optional<ChildExit> e;
  pumpUntil(until, [&] { return (e = child_->poll()).has_value(); });
  pump();
  return e;
}

void CouplerSession::checkpoint(std::uint32_t step, double time_s, double dt) {
  msg::StepControl c;
  c.header(header(step, 0, time_s));
  c.dt_s(dt);
  c.action(msg::CHECKPOINT);
  c.keep_from_step(0);
  control_->write(c);
}

std::optional<msg::CheckpointReport> CouplerSession::awaitCheckpoint(
    std::uint32_t step, std::chrono::milliseconds timeout) {
  std::optional<msg::CheckpointReport> got;
  pumpUntil(Clock::now() + timeout, [&] {
    got = checkpoints_->takeFirst(
        [&](const msg::CheckpointReport& r) { return r.header().step() == step; });
    return got.has_value();
  });
  return got;
}

}  // namespace railcosim::conformance
