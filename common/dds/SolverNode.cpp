#include "common/dds/SolverNode.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include <spdlog/spdlog.h>

#include "common/core/CheckpointError.hpp"
#include "common/core/StateFile.hpp"
#include "common/dds/MessageConversion.hpp"
#include "common/dds/SampleError.hpp"
#include "common/dds/TopicNames.hpp"

namespace railcosim::dds {

template <class Model>
bool SolverNode<Model>::couplerLost() const {
  if (!couplerId_) return false;
  // While the listener thread works on a sample it delivers no heartbeats either: count the
  // silence from the end of the last piece of work at the earliest.
  if (Clock::now() - lastWork_ < options_.peerTimeout) return false;
  return !peers_->lost({*couplerId_}, options_.peerTimeout).empty();
}

template <class Model>
bool SolverNode<Model>::admit(const char* topic, const TrustedSenders::Guid& writer) {
  if (trust_.admits(writer)) return true;
  if (trust_.firstRefusal(writer, topic)) {
    spdlog::warn(
        "ignored {} from participant {}: not the coupler ({}) whose case this node "
        "joined; its further samples on this topic are ignored silently",
        topic, participantText(writer.guidPrefix), participantText(couplerParticipant_));
  }
  return false;
}

template <class Model>
bool SolverNode<Model>::consistent(const msg::StepControl& c) {
  const auto n = c.header().step();
  bool ok = c.header().iteration() == 0;
  switch (c.action()) {
    case msg::BEGIN_STEP:
    case msg::FINISH:
      ok = ok && !inStep_ && n == nextStep_;
      break;
    case msg::ACCEPT_STEP:
      ok = ok && inStep_ && n == step_.step;
      break;
    case msg::ABORT:  // carries the steps the coupler accepted: this one's or one less
      ok = ok && (n == nextStep_ || n + 1 == nextStep_);
      break;
    case msg::CHECKPOINT:  // of the step just accepted
      ok = ok && !inStep_ && n + 1 == nextStep_;
      break;
    case msg::ITERATE:
      break;
  }
  static constexpr const char* kActions[] = {"BEGIN_STEP", "ITERATE", "ACCEPT_STEP",
                                             "FINISH",     "ABORT",   "CHECKPOINT"};
  const auto action = static_cast<unsigned>(c.action());
  if (!ok && inconsistent_++ == 0) {
    spdlog::warn(
        "ignored a control sample of the coupler that does not fit the protocol: "
        "{} step {}, iteration {} (expected step {}{}); further ones are ignored too",
        action < 6 ? kActions[action] : "unknown action", n, c.header().iteration(), nextStep_,
        inStep_ ? ", in step " + std::to_string(step_.step) : std::string());
  }
  return ok;
}

template <class Model>
int SolverNode<Model>::fail(NodeExit code, const std::string& message) {
  spdlog::error("{}", message);
  {
    std::lock_guard<std::mutex> lock(work_);
    if (!failure_) failure_ = Failure{code, message};  // the direct path stops here
  }
  if (status_) status_->set(msg::STATE_ERROR, message);
  const auto finish = [&] {
    std::lock_guard<std::mutex> lock(work_);
    closeLocked(true);
    return static_cast<int>(code);
  };
  if (!control_ || code == NodeExit::CouplerLost || code == NodeExit::Interrupted) {
    return finish();
  }
  // Give the coupler time to read the ERROR status and answer with ABORT (bounded wait).
  const auto deadline = Clock::now() + std::chrono::seconds(15);
  while (Clock::now() < deadline && !stop_->load()) {
    inbox_->waitUntil(Clock::now() + std::chrono::milliseconds(100),
                      [&] { return control_->queued() > 0; });
    while (auto c = control_->takeNext()) {
      // Before the case names the coupler, nobody's ABORT is trusted.
      if (trust_.bound() && (c->action() == msg::ABORT || c->action() == msg::FINISH)) {
        return finish();
      }
    }
    peers_->poll();
    if (couplerLost()) break;
  }
  return finish();
}

template <class Model>
void SolverNode<Model>::closeLocked(bool aborted) {
  closed_ = true;
  if (model_ && !finished_) {
    finished_ = true;
    model_->finish(aborted);
  }
}

template <class Model>
SolverNode<Model>::~SolverNode() {
  {
    std::lock_guard<std::mutex> lock(work_);  // waits for a handler in flight
    closed_ = true;
  }
  input_.reset();
  control_.reset();
  caseReader_.reset();
  peers_.reset();
}

template <class Model>
bool SolverNode<Model>::processable(const InMsg& m) const {
  return m.header().iteration() == msg::INITIAL_ITERATION ||
         (inStep_ && m.header().step() == step_.step);
}

template <class Model>
void SolverNode<Model>::handleControl(const msg::StepControl& c) {
  lastWork_ = Clock::now();
  if (!consistent(c)) {
    ++version_;
    return;
  }
  if (c.action() == msg::BEGIN_STEP) {
    step_ = core::StepInfo{c.header().step(), 0, c.header().time_s(), c.dt_s()};
    model_->saveCheckpoint();
    inStep_ = true;
    advanced_ = false;
    answered_.clear();
    if (status_->state() != msg::STATE_RUNNING) status_->set(msg::STATE_RUNNING, "running");
  } else if (c.action() == msg::ACCEPT_STEP) {
    if (!advanced_) {
      failure_ = Failure{NodeExit::SampleRejected, "ACCEPT_STEP for step " +
                                                       std::to_string(c.header().step()) +
                                                       " without an answered sub-iteration of it"};
      ++version_;
      return;
    }
    model_->acceptStep(step_);
    inStep_ = false;
    nextStep_ = step_.step + 1;
    msg::ChannelSample cs;
    cs.header(makeHeader(options_.dds.runId, step_.step, c.header().iteration(), step_.endTime()));
    cs.node(options_.nodeName);
    cs.values(model_->channelValues());
    channels_->write(cs);
  } else if (c.action() == msg::CHECKPOINT) {
    writeCheckpoint(c);
  }
  lastWork_ = Clock::now();
  ++version_;
}

template <class Model>
std::filesystem::path SolverNode<Model>::checkpointPath(std::uint32_t step) const {
  char name[32];
  std::snprintf(name, sizeof name, "step-%09u.state", static_cast<unsigned>(step));
  return options_.checkpointDir / options_.nodeName / name;
}

template <class Model>
void SolverNode<Model>::writeCheckpoint(const msg::StepControl& c) {
  const std::uint32_t n = c.header().step();
  const auto path = checkpointPath(n);
  msg::CheckpointReport rep;
  rep.header(makeHeader(options_.dds.runId, n, 0, c.header().time_s()));
  rep.node(options_.nodeName);
  rep.file(path.string().substr(0, 500));
  const auto t0 = Clock::now();
  try {
    core::StateWriter state(checkpointTag_, n);
    model_->saveState(state);
    const core::StateFileInfo info = core::StateFile::write(path, state);
    rep.ok(true);
    rep.checksum(info.checksum);
    rep.size_bytes(info.size_bytes);
    // Files of checkpoints the coupler no longer keeps (and of incomplete ones before them).
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(path.parent_path(), ec)) {
      unsigned old = 0;
      const std::string f = e.path().filename().string();
      if (std::sscanf(f.c_str(), "step-%9u.state", &old) == 1 && f.size() == 20 &&
          old < c.keep_from_step()) {
        std::filesystem::remove(e.path(), ec);
      }
    }
    try {
      model_->discardStatesBefore(c.keep_from_step());
    } catch (const std::exception& e) {
      spdlog::warn("checkpoint of step {}: the model's state of steps before {} stays: {}", n,
                   c.keep_from_step(), e.what());
    }
  } catch (const std::exception& e) {
    rep.ok(false);
    rep.message(std::string(e.what()).substr(0, 1000));
    spdlog::warn("checkpoint of step {} not saved: {}", n, e.what());
  }
  rep.write_s(std::chrono::duration<double>(Clock::now() - t0).count());
  checkpointReports_->write(rep);
}

template <class Model>
void SolverNode<Model>::restoreCheckpointFile(const msg::CaseDescription& c) {
  const std::uint32_t n = c.restart_step();
  std::optional<std::uint64_t> checksum;
  for (const auto& f : c.checkpoint_files()) {
    if (f.node().to_string() == options_.nodeName) checksum = f.checksum();
  }
  if (!checksum) {
    throw core::CheckpointError("the checkpoint of step " + std::to_string(n) +
                                " holds no state of a node named '" + options_.nodeName +
                                "' (restart the nodes under the names of the first run)");
  }
  const auto t0 = Clock::now();
  core::StateReader state = core::StateFile::read(checkpointPath(n), checkpointTag_, n, checksum);
  model_->restoreState(state);
  state.finish();
  nextStep_ = n + 1;
  step_ = core::StepInfo{n, 0, c.header().time_s(), 0.0};
  spdlog::info("restored the state of step {} from {} in {:.6f} s", n, state.source(),
               std::chrono::duration<double>(Clock::now() - t0).count());
}

template <class Model>
void SolverNode<Model>::handleInput(const InMsg& m) {
  lastWork_ = Clock::now();
  try {
    if (m.header().iteration() == msg::INITIAL_ITERATION) {
      model_->setInitialInputs(fromMessage(m, bodies_, Traits::kInTopic));
    } else {
      answer(m);
    }
  } catch (const SampleError& e) {
    failure_ = Failure{NodeExit::SampleRejected, std::string("rejected a sample: ") + e.what()};
  } catch (const std::exception& e) {
    failure_ = Failure{NodeExit::SampleRejected, std::string("model failure: ") + e.what()};
  }
  lastWork_ = Clock::now();
  ++version_;
}

template <class Model>
void SolverNode<Model>::answer(const InMsg& m) {
  const auto k = m.header().iteration();
  if (answered_.count(k) != 0) {
    spdlog::warn("{} ({}) received twice; answered once already", Traits::kInTopic,
                 describe(m.header()));
    return;
  }
  const double expectedTime = step_.endTime();
  if (std::abs(m.header().time_s() - expectedTime) > 1e-9 * std::max(1.0, expectedTime)) {
    throw SampleError(std::string(Traits::kInTopic) + " (" + describe(m.header()) + "): time_s " +
                      std::to_string(m.header().time_s()) + " does not match the step end time " +
                      std::to_string(expectedTime));
  }
  const auto in = fromMessage(m, bodies_, Traits::kInTopic);
  if (advanced_) model_->restoreCheckpoint();
  core::StepInfo info = step_;
  info.iteration = k;
  model_->setInputs(in);
  model_->advance(info);
  advanced_ = true;
  answered_.insert(k);
  const auto out = model_->outputs();
  if (!core::allFinite(out)) {
    throw std::runtime_error("the model produced a non-finite output at " + describe(m.header()));
  }
  output_->write(toMessage(out, makeHeader(options_.dds.runId, step_.step, k, expectedTime)));
  status_->progress(step_.step, k, expectedTime);
  model_->afterAnswer();
}

template <class Model>
bool SolverNode<Model>::directAllowed() const {
  // Anything already queued is older than this sample: the main thread handles it first and
  // this one after it, so the protocol order never depends on which thread ran.
  // ready_ is set (under work_) only after control_ and input_ exist, so they are safe to use.
  return options_.answerOn == AnswerThread::Listener && ready_ && !closed_ && !failure_ &&
         control_->queued() == 0 && input_->queued() == 0;
}

template <class Model>
bool SolverNode<Model>::directControl(const msg::StepControl& c) {
  if (c.action() != msg::BEGIN_STEP && c.action() != msg::ACCEPT_STEP &&
      c.action() != msg::CHECKPOINT) {
    return false;
  }
  std::unique_lock<std::mutex> lock(work_, std::try_to_lock);
  if (!lock.owns_lock() || !directAllowed()) return false;
  handleControl(c);
  if (failure_) inbox_->notify();
  return true;
}

template <class Model>
bool SolverNode<Model>::directInput(const InMsg& m) {
  std::unique_lock<std::mutex> lock(work_, std::try_to_lock);
  if (!lock.owns_lock() || !directAllowed() || !processable(m)) return false;
  handleInput(m);
  if (failure_) inbox_->notify();
  return true;
}

template <class Model>
int SolverNode<Model>::run(const std::atomic<bool>& stop) {
  stop_ = &stop;
  join();
  const std::optional<msg::CaseDescription> caseMsg = waitForCase();
  if (const auto code = refuseCase(caseMsg)) return *code;
  peers_->poll();
  std::unique_lock<std::mutex> lock(work_);
  findCoupler();
  if (const auto code = configure(*caseMsg, lock)) return *code;
  return supervise(lock);
}

template <class Model>
void SolverNode<Model>::join() {
  participant_ = std::make_unique<Participant>(options_.dds, options_.nodeName);
  inbox_ = std::make_unique<Inbox>();
  status_ = std::make_unique<StatusPublisher>(*participant_, options_.nodeName, Traits::kRole);
  peers_ = std::make_unique<PeerDirectory>(*participant_, *inbox_);
  caseReader_ = std::make_unique<Reader<msg::CaseDescription>>(*participant_, topic::kCase,
                                                               TopicKind::Case, *inbox_);
  // The direct handlers decline everything until ready_ (set under work_ once the model, the
  // readers and the writers exist) and after closed_.
  control_ = std::make_unique<Reader<msg::StepControl>>(
      *participant_, topic::kControl, TopicKind::Control, *inbox_,
      [this](const msg::StepControl& c) { return directControl(c); },
      [this](const msg::StepControl&, const TrustedSenders::Guid& w) {
        return admit(topic::kControl, w);
      });
  input_ = std::make_unique<Reader<InMsg>>(
      *participant_, Traits::kInTopic, TopicKind::Data, *inbox_,
      [this](const InMsg& m) { return directInput(m); },
      [this](const InMsg&, const TrustedSenders::Guid& w) { return admit(Traits::kInTopic, w); });
  output_ = std::make_unique<Writer<typename Traits::OutMsg>>(*participant_, Traits::kOutTopic,
                                                              TopicKind::Data);
  catalog_ = std::make_unique<Writer<msg::ChannelCatalog>>(*participant_, topic::kChannelCatalog,
                                                           TopicKind::Durable);
  channels_ = std::make_unique<Writer<msg::ChannelSample>>(*participant_, topic::kChannels,
                                                           TopicKind::Data);
  checkpointReports_ = std::make_unique<Writer<msg::CheckpointReport>>(
      *participant_, topic::kCheckpoint, TopicKind::Data);
  status_->set(msg::STATE_WAITING, "waiting for the case on " + std::string(topic::kCase));
  spdlog::info("joined run '{}' on domain {} ({}{}), waiting for the case", options_.dds.runId,
               options_.dds.domainId, toString(options_.dds.transport),
               options_.dds.securityDir.empty()
                   ? std::string()
                   : ", DDS-Security identity '" + options_.dds.identity + "'");
}

template <class Model>
std::optional<msg::CaseDescription> SolverNode<Model>::waitForCase() {
  std::optional<msg::CaseDescription> caseMsg;
  const auto caseDeadline = Clock::now() + options_.startupTimeout;
  while (!caseMsg && Clock::now() < caseDeadline && !stop_->load()) {
    inbox_->waitUntil(std::min(caseDeadline, Clock::now() + std::chrono::milliseconds(200)),
                      [&] { return caseReader_->queued() > 0; });
    if (auto r = caseReader_->takeNextReceived()) {
      caseMsg = std::move(r->sample);
      // The writer of the case is the coupler of this node's run: from now on only its
      // participant is obeyed, and what others wrote before is purged unread.
      couplerParticipant_ = r->sender.guidPrefix;
      trust_.bind({couplerParticipant_});
      const auto untrusted = [this](const TrustedSenders::Guid& w) { return !trust_.admits(w); };
      const auto purged = control_->discardFrom(untrusted) + input_->discardFrom(untrusted);
      if (purged > 0) {
        spdlog::warn(
            "ignored {} samples written before the case by participants other than "
            "the coupler ({})",
            purged, participantText(couplerParticipant_));
      }
    }
  }
  return caseMsg;
}

template <class Model>
std::optional<int> SolverNode<Model>::refuseCase(
    const std::optional<msg::CaseDescription>& caseMsg) {
  const std::string& runId = options_.dds.runId;
  if (stop_->load()) return fail(NodeExit::Interrupted, "interrupted while waiting for the case");
  if (!caseMsg) {
    return fail(NodeExit::Timeout, "no case received on " + std::string(topic::kCase) + " within " +
                                       std::to_string(options_.startupTimeout.count() / 1000) +
                                       " s: is coupler_node running with run id '" + runId +
                                       "' on domain " + std::to_string(options_.dds.domainId) +
                                       "?");
  }
  if (caseMsg->schema_version() != msg::SCHEMA_VERSION) {
    return fail(NodeExit::ConfigError, "the coupler speaks schema version " +
                                           std::to_string(caseMsg->schema_version()) +
                                           ", this node " + std::to_string(msg::SCHEMA_VERSION));
  }
  return std::nullopt;
}

template <class Model>
void SolverNode<Model>::findCoupler() {
  if (const auto p = peers_->ofParticipant(couplerParticipant_)) {
    couplerId_ = p->id();
    coupler_ = p->node;
  }
}

template <class Model>
std::optional<int> SolverNode<Model>::configure(const msg::CaseDescription& c,
                                                std::unique_lock<std::mutex>& lock) {
  status_->set(msg::STATE_CONFIGURING, "configuring from " + c.case_name().to_string());
  try {
    model_ = factory_(c.yaml_text(), c.case_name().to_string());
  } catch (const std::exception& e) {
    lock.unlock();
    return fail(NodeExit::ConfigError, e.what());
  }
  checkpointTag_ = c.checkpoint_tag().to_string();
  if (c.restart()) {
    try {
      restoreCheckpointFile(c);
    } catch (const std::exception& e) {
      lock.unlock();
      return fail(NodeExit::ConfigError, std::string("cannot restart: ") + e.what());
    }
  }
  const auto initial = model_->outputs();
  bodies_ = initial.size();
  const auto catalog = model_->channelCatalog();
  if (catalog.size() > msg::MAX_CHANNELS) {
    lock.unlock();
    return fail(NodeExit::ConfigError, "the model declares " + std::to_string(catalog.size()) +
                                           " channels; at most " +
                                           std::to_string(msg::MAX_CHANNELS) + " are allowed");
  }
  publishInitialState(catalog, initial);
  return std::nullopt;
}

template <class Model>
void SolverNode<Model>::publishInitialState(const std::vector<core::ChannelInfo>& catalog,
                                            const Output& initial) {
  const std::string& runId = options_.dds.runId;
  msg::ChannelCatalog cat;
  cat.header(makeHeader(runId, 0, msg::INITIAL_ITERATION, 0.0));
  cat.node(options_.nodeName);
  for (const auto& c : catalog) {
    msg::ChannelInfo ci;
    ci.name(c.name);
    ci.unit(c.unit);
    cat.channels().push_back(ci);
  }
  catalog_->write(cat);
  output_->write(toMessage(initial, makeHeader(runId, 0, msg::INITIAL_ITERATION, 0.0)));
  {
    msg::ChannelSample cs;
    cs.header(makeHeader(runId, 0, msg::INITIAL_ITERATION, 0.0));
    cs.node(options_.nodeName);
    cs.values(model_->channelValues());
    channels_->write(cs);
  }
  status_->set(msg::STATE_READY, "ready: " + std::to_string(bodies_) + " bodies, " +
                                     std::to_string(catalog.size()) + " channels");
  spdlog::info("ready: {} bodies, {} channels ({} thread answers)", bodies_, catalog.size(),
               toString(options_.answerOn));
  ready_ = true;
  lastWork_ = Clock::now();
}

template <class Model>
int SolverNode<Model>::supervise(std::unique_lock<std::mutex>& lock) {
  for (;;) {
    if (const auto code = checkSupervision(lock)) return *code;
    std::optional<int> end;
    if (handleNextQueued(end)) {
      if (end) return *end;
      continue;
    }
    dropStaleInputs();
    waitForWork(lock);
  }
}

template <class Model>
std::optional<int> SolverNode<Model>::checkSupervision(std::unique_lock<std::mutex>& lock) {
  if (stop_->load()) {
    failure_ = Failure{NodeExit::Interrupted, "interrupted"};  // shuts the direct path
    lock.unlock();
    return fail(NodeExit::Interrupted, "interrupted");
  }
  if (failure_) {
    const Failure f = *failure_;
    lock.unlock();
    return fail(f.code, f.message);
  }
  peers_->poll();
  if (!couplerId_) findCoupler();
  if (couplerLost()) {
    const std::string message = "lost the coupler '" + coupler_ + "': no heartbeat for " +
                                std::to_string(options_.peerTimeout.count()) + " ms";
    failure_ = Failure{NodeExit::CouplerLost, message};
    lock.unlock();
    return fail(NodeExit::CouplerLost, message);
  }
  if (Clock::now() - lastWork_ > options_.idleTimeout) {
    const std::string message = "no command from the coupler within " +
                                std::to_string(options_.idleTimeout.count() / 1000) + " s";
    failure_ = Failure{NodeExit::Timeout, message};
    lock.unlock();
    return fail(NodeExit::Timeout, message);
  }
  return std::nullopt;
}

template <class Model>
bool SolverNode<Model>::handleNextQueued(std::optional<int>& end) {
  // The initial input comes before BEGIN_STEP 0 (docs/protocol.md §3); take it first, as the
  // direct path does, when both wait in the queues.
  if (auto in = input_->takeFirst(
          [](const InMsg& m) { return m.header().iteration() == msg::INITIAL_ITERATION; })) {
    handleInput(*in);
    return true;
  }
  if (auto c = control_->takeNext()) {
    end = handleQueuedControl(*c);
    return true;
  }
  if (auto in = input_->takeFirst([&](const InMsg& m) { return processable(m); })) {
    handleInput(*in);
    return true;
  }
  return false;
}

template <class Model>
std::optional<int> SolverNode<Model>::handleQueuedControl(const msg::StepControl& c) {
  if ((c.action() == msg::FINISH || c.action() == msg::ABORT) && !consistent(c)) {
    return std::nullopt;
  }
  switch (c.action()) {
    case msg::BEGIN_STEP:
    case msg::ACCEPT_STEP:
    case msg::CHECKPOINT:
      handleControl(c);
      break;
    case msg::FINISH:
      closeLocked(false);
      status_->set(msg::STATE_FINISHED, "finished");
      spdlog::info("finished");
      return static_cast<int>(NodeExit::Finished);
    case msg::ABORT:
      closeLocked(true);
      status_->set(msg::STATE_ABORTED, "aborted by the coupler: " + c.reason().to_string());
      spdlog::warn("aborted by the coupler: {}", c.reason().to_string());
      return static_cast<int>(NodeExit::Aborted);
    case msg::ITERATE:
      lastWork_ = Clock::now();
      break;
  }
  return std::nullopt;
}

template <class Model>
void SolverNode<Model>::dropStaleInputs() {
  // Samples of steps already accepted are stale (a coupler never sends them): drop them.
  const auto stale = input_->discard([&](const InMsg& m) {
    return m.header().iteration() != msg::INITIAL_ITERATION &&
           (m.header().step() < step_.step || (!inStep_ && m.header().step() == step_.step &&
                                               answered_.count(m.header().iteration())));
  });
  if (stale > 0) spdlog::warn("dropped {} stale input samples", stale);
}

template <class Model>
void SolverNode<Model>::waitForWork(std::unique_lock<std::mutex>& lock) {
  // The wait must not take work_ (the listener thread takes work_, then a reader's mutex):
  // the predicate judges queued inputs against a copy of the step state, and any handler run
  // meanwhile on the listener thread bumps version_, which ends the wait.
  const std::uint64_t seen = version_.load();
  const bool inStep = inStep_;
  const std::uint32_t step = step_.step;
  lock.unlock();
  inbox_->waitUntil(Clock::now() + std::chrono::milliseconds(100), [&] {
    return control_->queued() > 0 || stop_->load() || version_.load() != seen ||
           input_->any([&](const InMsg& m) {
             return m.header().iteration() == msg::INITIAL_ITERATION ||
                    (inStep && m.header().step() == step);
           });
  });
  lock.lock();
}

template class SolverNode<core::FluidModel>;
template class SolverNode<core::DynamicsModel>;

}  // namespace railcosim::dds
