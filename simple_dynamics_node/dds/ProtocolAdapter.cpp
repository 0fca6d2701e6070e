#include "dds/ProtocolAdapter.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "config/SettingsReader.hpp"
#include "model/ModelFactory.hpp"
#include "model/StateFile.hpp"

namespace simple_dynamics::dds {

namespace msg = railcosim::msg;

namespace {

msg::SampleHeader header(const std::string& runId, std::uint32_t step, std::uint32_t iteration,
                         double time_s) {
  msg::SampleHeader h;
  h.run_id(runId);
  h.step(step);
  h.iteration(iteration);
  h.time_s(time_s);
  return h;
}

std::string describe(const msg::SampleHeader& h) {
  if (h.iteration() == msg::INITIAL_ITERATION) return "initial state";
  return "step " + std::to_string(h.step()) + ", iteration " + std::to_string(h.iteration());
}

bool sameTime(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

}  // namespace

ProtocolAdapter::ProtocolAdapter(AdapterOptions options) : options_(std::move(options)) {}

ProtocolAdapter::~ProtocolAdapter() = default;

void ProtocolAdapter::pollStatus() {
  while (auto s = statusReader_->takeNext()) {
    if (s->role() != msg::ROLE_COUPLER) continue;
    if (coupler_.empty()) coupler_ = s->node().to_string();
    if (s->node().to_string() != coupler_) continue;
    couplerSeen_ = Clock::now();
    couplerDone_ = s->state() == msg::STATE_FINISHED || s->state() == msg::STATE_ABORTED;
  }
}

bool ProtocolAdapter::couplerLost() const {
  return !coupler_.empty() && !couplerDone_ && Clock::now() - couplerSeen_ > options_.peerTimeout;
}

int ProtocolAdapter::fail(ExitCode code, msg::NodeState state, const std::string& message) {
  if (state == msg::STATE_ERROR)
    spdlog::error("{}", message);
  else
    spdlog::warn("{}", message);
  if (status_) status_->set(state, message);
  if (!control_ || code == ExitCode::CouplerLost || code == ExitCode::Interrupted ||
      code == ExitCode::Timeout) {
    return static_cast<int>(code);
  }
  // Give the coupler time to read the ERROR status and answer with ABORT (at most 15 s).
  const auto deadline = Clock::now() + std::chrono::seconds(15);
  while (Clock::now() < deadline && !stop_->load()) {
    while (auto c = control_->takeNext()) {
      if (c->action() == msg::ABORT || c->action() == msg::FINISH) return static_cast<int>(code);
    }
    pollStatus();
    if (couplerLost()) break;
    wakeup_.waitFor(std::chrono::milliseconds(100));
  }
  return static_cast<int>(code);
}

std::vector<model::BodyLoad> ProtocolAdapter::checkedLoads(const msg::AeroLoads& m,
                                                           const std::string& where) const {
  const auto& b = m.bodies();
  const std::size_t n = model_->bodies();
  if (m.header().run_id().to_string() != options_.participant.runId) {
    throw std::invalid_argument(where + ": header.run_id '" + m.header().run_id().to_string() +
                                "' is not this run's '" + options_.participant.runId + "'");
  }
  if (b.size() != n) {
    throw std::invalid_argument(where + ": bodies has " + std::to_string(b.size()) +
                                " entries, the case has " + std::to_string(n) + " cars");
  }
  std::vector<model::BodyLoad> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = where + ": bodies[" + std::to_string(i) + "]";
    if (b[i].body() != i) {
      throw std::invalid_argument(at + ".body = " + std::to_string(b[i].body()) +
                                  ": bodies out of order");
    }
    for (std::size_t j = 0; j < 3; ++j) {
      if (!std::isfinite(b[i].force()[j])) {
        throw std::invalid_argument(at + ".force[" + std::to_string(j) + "] is not finite");
      }
      if (!std::isfinite(b[i].moment()[j])) {
        throw std::invalid_argument(at + ".moment[" + std::to_string(j) + "] is not finite");
      }
      out[i].force[j] = b[i].force()[j];
      out[i].moment[j] = b[i].moment()[j];
    }
  }
  return out;
}

void ProtocolAdapter::publishKinematics(std::uint32_t step, std::uint32_t iteration,
                                        double time_s) {
  msg::BodyKinematics k;
  k.header(header(options_.participant.runId, step, iteration, time_s));
  const auto motion = model_->outputs();
  for (std::size_t i = 0; i < motion.size(); ++i) {
    msg::BodyState s;
    s.body(static_cast<uint32_t>(i));
    for (std::size_t j = 0; j < 6; ++j) {
      if (!std::isfinite(motion[i].pos[j]) || !std::isfinite(motion[i].vel[j]) ||
          !std::isfinite(motion[i].acc[j])) {
        throw std::runtime_error(
            "the model produced a non-finite state at t = " + std::to_string(time_s) + " s");
      }
      s.pos()[j] = motion[i].pos[j];
      s.vel()[j] = motion[i].vel[j];
      s.acc()[j] = motion[i].acc[j];
    }
    k.bodies().push_back(s);
  }
  kinematics_->write(k);
}

void ProtocolAdapter::publishChannels(std::uint32_t step, std::uint32_t iteration, double time_s) {
  msg::ChannelSample c;
  c.header(header(options_.participant.runId, step, iteration, time_s));
  c.node(options_.participant.nodeName);
  c.values(model_->channelValues());
  channels_->write(c);
}

void ProtocolAdapter::handleLoads(const msg::AeroLoads& m) {
  const std::string where = "railcosim/loads/applied (" + describe(m.header()) + ")";
  if (m.header().iteration() == msg::INITIAL_ITERATION) {
    // The fluid's initial loads: the start-of-step value of step 0.
    if (!sameTime(m.header().time_s(), 0.0)) {
      throw std::invalid_argument(where + ": time_s " + std::to_string(m.header().time_s()) +
                                  " is not 0 (initial state)");
    }
    const auto loads = checkedLoads(m, where);
    if (!(step_ == 0 && advanced_) && sameTime(model_->time(), 0.0)) {
      model_->setStartLoads(loads);
      model_->saveCheckpoint();
    }
    return;
  }
  const std::uint32_t k = m.header().iteration();
  if (answered_.count(k) != 0) {
    spdlog::warn("{} received twice; answered once already", where);
    return;
  }
  const double end = stepStart_s_ + dt_s_;
  if (!sameTime(m.header().time_s(), end)) {
    throw std::invalid_argument(where + ": time_s " + std::to_string(m.header().time_s()) +
                                " is not the step end time t_n + dt = " + std::to_string(end));
  }
  const auto loads = checkedLoads(m, where);
  if (advanced_) model_->restoreCheckpoint();
  model_->setEndLoads(loads);
  model_->advance(dt_s_);
  advanced_ = true;
  answered_.insert(k);
  publishKinematics(step_, k, end);
  status_->progress(step_, k, end);
}

std::optional<int> ProtocolAdapter::handleControl(const msg::StepControl& c) {
  switch (c.action()) {
    case msg::BEGIN_STEP:
      if (!std::isfinite(c.dt_s()) || !(c.dt_s() > 0.0) ||
          !sameTime(c.header().time_s(), model_->time())) {
        return fail(ExitCode::Rejected, msg::STATE_ERROR,
                    "rejected a sample: railcosim/control (step " +
                        std::to_string(c.header().step()) + "): BEGIN_STEP at time_s " +
                        std::to_string(c.header().time_s()) + " with dt_s " +
                        std::to_string(c.dt_s()) +
                        ", the node is at t = " + std::to_string(model_->time()) + " s");
      }
      step_ = c.header().step();
      stepStart_s_ = c.header().time_s();
      dt_s_ = c.dt_s();
      model_->saveCheckpoint();
      inStep_ = true;
      advanced_ = false;
      answered_.clear();
      if (step_ == 0) status_->set(msg::STATE_RUNNING, "running");
      return std::nullopt;
    case msg::ACCEPT_STEP:
      if (!inStep_ || c.header().step() != step_ || !advanced_) {
        return fail(ExitCode::Rejected, msg::STATE_ERROR,
                    "rejected a sample: railcosim/control (step " +
                        std::to_string(c.header().step()) +
                        "): ACCEPT_STEP without an answered sub-iteration of that step");
      }
      model_->acceptStep();
      inStep_ = false;
      publishChannels(step_, 0, stepStart_s_ + dt_s_);
      return std::nullopt;
    case msg::FINISH:
      status_->set(msg::STATE_FINISHED, "finished");
      spdlog::info("finished at t = {} s", model_->time());
      return static_cast<int>(ExitCode::Finished);
    case msg::ABORT:
      status_->set(msg::STATE_ABORTED, "aborted by the coupler: " + c.reason().to_string());
      spdlog::warn("aborted by the coupler: {}", c.reason().to_string());
      return static_cast<int>(ExitCode::Aborted);
    case msg::CHECKPOINT:
      if (inStep_ || c.header().step() != step_) return std::nullopt;  // not of this protocol state
      writeCheckpoint(c);
      return std::nullopt;
    case msg::ITERATE:
      return std::nullopt;
  }
  return std::nullopt;
}

std::filesystem::path ProtocolAdapter::checkpointPath(std::uint32_t step) const {
  char name[32];
  std::snprintf(name, sizeof name, "step-%09u.state", static_cast<unsigned>(step));
  return options_.checkpointDir / options_.participant.nodeName / name;
}

void ProtocolAdapter::writeCheckpoint(const msg::StepControl& c) {
  const std::uint32_t n = c.header().step();
  const auto path = checkpointPath(n);
  msg::CheckpointReport r;
  r.header(header(options_.participant.runId, n, 0, c.header().time_s()));
  r.node(options_.participant.nodeName);
  r.file(path.string().substr(0, 500));
  const auto t0 = Clock::now();
  try {
    r.checksum(model::StateFile::write(path, model_->stateValues()));
    r.size_bytes(std::filesystem::file_size(path));
    r.ok(true);
    // Files of steps before the oldest checkpoint the coupler keeps.
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(path.parent_path(), ec)) {
      unsigned old = 0;
      const std::string f = e.path().filename().string();
      if (f.size() == 20 && std::sscanf(f.c_str(), "step-%9u.state", &old) == 1 &&
          old < c.keep_from_step()) {
        std::filesystem::remove(e.path(), ec);
      }
    }
  } catch (const std::exception& e) {
    r.ok(false);
    r.message(std::string(e.what()).substr(0, 1000));
    spdlog::warn("checkpoint of step {} not saved: {}", n, e.what());
  }
  r.write_s(std::chrono::duration<double>(Clock::now() - t0).count());
  checkpoints_->write(r);
}

void ProtocolAdapter::restoreCheckpoint(const msg::CaseDescription& c) {
  const std::uint32_t n = c.restart_step();
  for (const auto& f : c.checkpoint_files()) {
    if (f.node().to_string() != options_.participant.nodeName) continue;
    model_->restoreStateValues(model::StateFile::read(checkpointPath(n), f.checksum()));
    step_ = n;
    spdlog::info("restored the state of step {} from {}", n, checkpointPath(n).string());
    return;
  }
  throw std::runtime_error("the checkpoint of step " + std::to_string(n) +
                           " holds no state of a node named '" + options_.participant.nodeName +
                           "'");
}

int ProtocolAdapter::run(const std::atomic<bool>& stop) {
  stop_ = &stop;
  join();
  std::string couplerParticipant;  // GUID prefix of the case's writer: the only one obeyed
  const std::optional<msg::CaseDescription> caseMsg = waitForCase(couplerParticipant);
  pollStatus();
  if (const auto code = refuseCase(caseMsg)) return *code;
  if (const auto code = configure(*caseMsg, couplerParticipant)) return *code;
  return supervise();
}

void ProtocolAdapter::join() {
  const std::string& name = options_.participant.nodeName;
  participant_ = std::make_unique<NodeParticipant>(options_.participant);
  status_ = std::make_unique<StatusHeartbeat>(*participant_, name);
  statusReader_ = std::make_unique<std::remove_reference_t<decltype(*statusReader_)>>(
      *participant_, "railcosim/status", TopicQos::Status, wakeup_);
  caseReader_ = std::make_unique<std::remove_reference_t<decltype(*caseReader_)>>(
      *participant_, "railcosim/case", TopicQos::Durable1, wakeup_);
  control_ = std::make_unique<std::remove_reference_t<decltype(*control_)>>(
      *participant_, "railcosim/control", TopicQos::Stream, wakeup_);
  loads_ = std::make_unique<LoadsReader>(*participant_, "railcosim/loads/applied", TopicQos::Stream,
                                         wakeup_);
  kinematics_ = std::make_unique<std::remove_reference_t<decltype(*kinematics_)>>(
      *participant_, "railcosim/kinematics/solved", TopicQos::Stream);
  catalog_ = std::make_unique<std::remove_reference_t<decltype(*catalog_)>>(
      *participant_, "railcosim/channels/catalog", TopicQos::Durable1);
  channels_ = std::make_unique<std::remove_reference_t<decltype(*channels_)>>(
      *participant_, "railcosim/channels", TopicQos::Stream);
  checkpoints_ = std::make_unique<std::remove_reference_t<decltype(*checkpoints_)>>(
      *participant_, "railcosim/checkpoint", TopicQos::Stream);
  status_->set(msg::STATE_WAITING, "waiting for the case on railcosim/case");
  spdlog::info("joined run '{}' on domain {} ({}), waiting for the case",
               options_.participant.runId, options_.participant.domain,
               options_.participant.transport);
}

std::optional<msg::CaseDescription> ProtocolAdapter::waitForCase(std::string& couplerParticipant) {
  std::optional<msg::CaseDescription> caseMsg;
  const auto caseDeadline = Clock::now() + options_.startupTimeout;
  while (!caseMsg && Clock::now() < caseDeadline && !stop_->load()) {
    if (auto withSender = caseReader_->takeNextWithSender()) {
      caseMsg = std::move(withSender->first);
      couplerParticipant = std::move(withSender->second);
    }
    if (!caseMsg) wakeup_.waitFor(std::chrono::milliseconds(100));
  }
  return caseMsg;
}

std::optional<int> ProtocolAdapter::refuseCase(const std::optional<msg::CaseDescription>& caseMsg) {
  if (stop_->load()) {
    return fail(ExitCode::Interrupted, msg::STATE_ABORTED,
                "interrupted while waiting for the case");
  }
  if (!caseMsg) {
    return fail(ExitCode::Timeout, msg::STATE_ERROR,
                "no case on railcosim/case within " +
                    std::to_string(options_.startupTimeout.count() / 1000) +
                    " s: is coupler_node running with run id '" + options_.participant.runId +
                    "' on domain " + std::to_string(options_.participant.domain) + "?");
  }
  if (caseMsg->schema_version() != msg::SCHEMA_VERSION) {
    return fail(ExitCode::ConfigError, msg::STATE_ERROR,
                "the coupler speaks schema version " + std::to_string(caseMsg->schema_version()) +
                    ", this node " + std::to_string(msg::SCHEMA_VERSION));
  }
  return std::nullopt;
}

std::optional<int> ProtocolAdapter::configure(const msg::CaseDescription& c,
                                              const std::string& couplerParticipant) {
  // From here on, control and applied loads are taken only from the coupler that wrote this
  // case: a forged ABORT or FINISH from another participant is ignored (docs/security.md §2).
  control_->trustOnly(couplerParticipant);
  loads_->trustOnly(couplerParticipant);
  status_->set(msg::STATE_CONFIGURING, "configuring from " + c.case_name().to_string());
  try {
    model_ = model::makeModel(config::SettingsReader::fromText(c.yaml_text()));
  } catch (const std::exception& e) {
    return fail(ExitCode::ConfigError, msg::STATE_ERROR, e.what());
  }
  if (c.restart()) {
    try {
      restoreCheckpoint(c);
    } catch (const std::exception& e) {
      return fail(ExitCode::ConfigError, msg::STATE_ERROR,
                  std::string("cannot restart: ") + e.what());
    }
  }
  publishInitialState();
  return std::nullopt;
}

void ProtocolAdapter::publishInitialState() {
  msg::ChannelCatalog cat;
  cat.header(header(options_.participant.runId, 0, msg::INITIAL_ITERATION, 0.0));
  cat.node(options_.participant.nodeName);
  const auto names = model_->channelNames();
  const auto units = model_->channelUnits();
  for (std::size_t i = 0; i < names.size(); ++i) {
    msg::ChannelInfo ci;
    ci.name(names[i]);
    ci.unit(units[i]);
    cat.channels().push_back(ci);
  }
  catalog_->write(cat);
  publishKinematics(0, msg::INITIAL_ITERATION, 0.0);
  publishChannels(0, msg::INITIAL_ITERATION, 0.0);
  status_->set(msg::STATE_READY, "ready: " + std::to_string(model_->bodies()) + " bodies, " +
                                     std::to_string(names.size()) + " channels");
  spdlog::info("ready: {} car bodies, {} channels", model_->bodies(), names.size());
}

int ProtocolAdapter::supervise() {
  auto idleDeadline = Clock::now() + options_.idleTimeout;
  for (;;) {
    if (const auto code = checkSupervision(idleDeadline)) return *code;
    bool worked = false;
    if (const auto code = handleQueued(worked)) return *code;
    dropStaleLoads();
    if (worked) {
      idleDeadline = Clock::now() + options_.idleTimeout;
      continue;
    }
    wakeup_.waitFor(std::chrono::milliseconds(100));
  }
}

std::optional<int> ProtocolAdapter::checkSupervision(Clock::time_point idleDeadline) {
  if (stop_->load()) return fail(ExitCode::Interrupted, msg::STATE_ABORTED, "interrupted");
  pollStatus();
  if (couplerLost()) {
    return fail(ExitCode::CouplerLost, msg::STATE_ERROR,
                "lost the coupler '" + coupler_ + "': no heartbeat for " +
                    std::to_string(options_.peerTimeout.count()) + " ms");
  }
  if (Clock::now() > idleDeadline) {
    return fail(ExitCode::Timeout, msg::STATE_ERROR,
                "no command from the coupler within " +
                    std::to_string(options_.idleTimeout.count() / 1000) + " s");
  }
  return std::nullopt;
}

std::optional<int> ProtocolAdapter::handleQueued(bool& worked) {
  while (auto c = control_->takeNext()) {
    worked = true;
    if (auto code = handleControl(*c)) return *code;
  }
  const auto processable = [&](const msg::AeroLoads& m) {
    return m.header().iteration() == msg::INITIAL_ITERATION ||
           (inStep_ && m.header().step() == step_);
  };
  if (auto l = loads_->take(processable)) {
    worked = true;
    try {
      handleLoads(*l);
    } catch (const std::invalid_argument& e) {
      return fail(ExitCode::Rejected, msg::STATE_ERROR,
                  std::string("rejected a sample: ") + e.what());
    } catch (const std::exception& e) {
      return fail(ExitCode::Rejected, msg::STATE_ERROR, std::string("model failure: ") + e.what());
    }
  }
  return std::nullopt;
}

void ProtocolAdapter::dropStaleLoads() {
  // Samples of steps already accepted are stale: drop them.
  while (loads_->take([&](const msg::AeroLoads& m) {
    return m.header().iteration() != msg::INITIAL_ITERATION &&
           (m.header().step() < step_ || (!inStep_ && m.header().step() == step_ &&
                                          answered_.count(m.header().iteration()) != 0));
  })) {
    spdlog::warn("dropped a stale applied-loads sample");
  }
}

}  // namespace simple_dynamics::dds
