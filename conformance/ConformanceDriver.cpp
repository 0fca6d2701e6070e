#include "conformance/ConformanceDriver.hpp"

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "common/config/CaseDocument.hpp"
#include "common/dds/PeerDirectory.hpp"

namespace railcosim::conformance {

namespace {

using std::chrono::milliseconds;

milliseconds ms(double s) {
  return milliseconds(static_cast<long>(s * 1e3));
}

std::string fmt(double v, int precision = 3) {
  std::ostringstream os;
  os.precision(precision);
  os << std::fixed << v;
  return os.str();
}

bool bitEqual(const msg::BodyKinematics& a, const msg::BodyKinematics& b) {
  if (a.bodies().size() != b.bodies().size()) return false;
  for (std::size_t i = 0; i < a.bodies().size(); ++i) {
    const auto &x = a.bodies()[i], &y = b.bodies()[i];
    if (std::memcmp(x.pos().data(), y.pos().data(), sizeof(double) * 6) != 0 ||
        std::memcmp(x.vel().data(), y.vel().data(), sizeof(double) * 6) != 0 ||
        std::memcmp(x.acc().data(), y.acc().data(), sizeof(double) * 6) != 0) {
      return false;
    }
  }
  return true;
}

/// "" if the answer is well formed for (step, iteration) at time, else what is wrong.
std::string answerProblem(const msg::BodyKinematics& k, const std::string& runId,
                          std::size_t bodies, std::uint32_t step, std::uint32_t iteration,
                          double time_s) {
  if (k.header().run_id().to_string() != runId) return "header.run_id is not the run's";
  if (k.header().step() != step || k.header().iteration() != iteration)
    return "wrong step/iteration";
  if (std::abs(k.header().time_s() - time_s) > 1e-9 * std::max(1.0, time_s)) {
    return "time_s " + std::to_string(k.header().time_s()) +
           " is not t_n + dt = " + std::to_string(time_s);
  }
  if (k.bodies().size() != bodies) return std::to_string(k.bodies().size()) + " bodies";
  for (std::size_t i = 0; i < bodies; ++i) {
    if (k.bodies()[i].body() != i) return "bodies out of order";
    for (int j = 0; j < 6; ++j) {
      if (!std::isfinite(k.bodies()[i].pos()[j]) || !std::isfinite(k.bodies()[i].vel()[j]) ||
          !std::isfinite(k.bodies()[i].acc()[j])) {
        return "a non-finite value";
      }
    }
  }
  return {};
}

/// Largest gap between consecutive status samples (and from the last one to `end`).
double maxGap(const std::vector<StatusSeen>& h, std::size_t from,
              std::chrono::steady_clock::time_point end) {
  double gap = 0.0;
  for (std::size_t i = from + 1; i < h.size(); ++i) {
    gap = std::max(gap, std::chrono::duration<double>(h[i].at - h[i - 1].at).count());
  }
  if (from < h.size())
    gap = std::max(gap, std::chrono::duration<double>(end - h.back().at).count());
  return gap;
}

}  // namespace

ConformanceDriver::ConformanceDriver(DriverOptions options, CheckReport& report)
    : options_(std::move(options)), report_(report) {
  const auto doc = config::CaseDocument::fromFile(options_.caseFile);
  caseText_ = doc.text();
  const YAML::Node root = YAML::Load(caseText_);
  try {
    dt_ = root["run"]["dt_s"].as<double>();
    const double tEnd = root["run"]["t_end_s"].as<double>();
    caseSteps_ = static_cast<int>(std::lround(tEnd / dt_));
    bodies_ = root["train"]["cars"].size();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(options_.caseFile + ": needs run.dt_s, run.t_end_s and train.cars");
  }
  if (!(dt_ > 0.0) || caseSteps_ < 1 || bodies_ == 0) {
    throw std::runtime_error(options_.caseFile + ": run.dt_s, run.t_end_s or train.cars invalid");
  }
  if (options_.domain < 0) {
    std::random_device rd;
    options_.domain = 1 + static_cast<int>(rd() % 200);
  }
  runPrefix_ = "conf-" + std::to_string(getpid());
}

SessionSetup ConformanceDriver::setup(const std::string& tag) const {
  SessionSetup s;
  s.nodeCommand = options_.nodeCommand;
  s.caseName = options_.caseFile.substr(options_.caseFile.find_last_of('/') + 1);
  s.caseText = caseText_;
  s.logFile = options_.logDir + "/node-" + tag + ".log";
  s.dds.domainId = options_.domain;
  s.dds.transport = dds::parseTransport(options_.transport);
  s.dds.discoveryServer = options_.discoveryServer;
  s.dds.runId = runPrefix_ + "-" + tag;
  if (!options_.security.empty()) {
    s.dds.securityDir = options_.security;
    s.dds.identity = "coupler";
  }
  s.bodies = bodies_;
  return s;
}

bool ConformanceDriver::bringUp(CouplerSession& s, bool record) {
  const auto join = s.awaitJoin(ms(options_.startupTimeout_s));
  if (record) {
    report_.record("joins", join.has_value(),
                   join ? "NodeStatus from the node after " + fmt(*join, 2) + " s"
                        : "no NodeStatus with role DYNAMICS within " +
                              fmt(options_.startupTimeout_s, 0) + " s");
  }
  if (!join) return false;
  const auto state = s.awaitReady(ms(options_.startupTimeout_s));
  const bool ready = state == msg::STATE_READY;
  std::string detail = ready ? "READY" : "state " + dds::toString(state);
  if (!ready && !s.statusHistory().empty()) detail += ": " + s.statusHistory().back().message;
  if (ready) {
    const std::string problem = s.checkInitialState(ms(5.0));
    if (record) {
      report_.record("ready", problem.empty(),
                     problem.empty() ? "READY, catalog of " + std::to_string(s.catalogSize()) +
                                           " channels, initial kinematics of " +
                                           std::to_string(bodies_) + " bodies, initial channels"
                                     : problem);
    }
    return problem.empty();
  }
  if (record) report_.record("ready", false, detail);
  return false;
}

void ConformanceDriver::mainSession() {
  const SessionSetup main = setup("main");
  CouplerSession s(main);
  if (!bringUp(s, true)) return;
  // Heartbeat while idle: 2.5 s of silence from the coupler's side.
  const std::size_t idleFrom = s.statusHistory().size() - 1;
  s.listen(milliseconds(2500));
  const double idleGap = maxGap(s.statusHistory(), idleFrom, CouplerSession::Clock::now());
  const std::size_t runFrom = s.statusHistory().size() - 1;

  s.sendInitialLoads();
  const int steps = std::min(options_.steps, caseSteps_);
  MainSessionChecks c;
  for (int n = 0; n < steps && c.allAnswered; ++n) mainStep(s, main.dds.runId, n, c);
  s.listen(milliseconds(300));  // late duplicates
  recordAnswersOnce(s, steps, c);
  if (!c.allAnswered) return;
  recordAnswerChecks(s, c);
  const double runGap = maxGap(s.statusHistory(), runFrom, CouplerSession::Clock::now());
  s.finish(steps, steps * dt_);
  recordFinish(s);
  const bool beats = idleGap <= 1.0 && runGap <= 1.0 && s.statusHistory().size() - idleFrom >= 4;
  report_.record("heartbeat", beats,
                 "largest NodeStatus gap " + fmt(idleGap, 2) + " s idle, " + fmt(runGap, 2) +
                     " s while stepping (limit 1 s, i.e. >= 1 Hz)");
}

void ConformanceDriver::mainStep(CouplerSession& s, const std::string& runId, int n,
                                 MainSessionChecks& c) {
  const auto step = static_cast<std::uint32_t>(n);
  const double end = (n + 1) * dt_;
  const auto answerTimeout = ms(options_.answerTimeout_s);
  s.beginStep(step, dt_);
  std::optional<msg::BodyKinematics> answer[3];
  for (std::uint32_t k = 0; k < 3; ++k) {
    // Iterations 0 and 1 carry identical loads (the redo); 2 carries others.
    s.sendLoads(s.makeLoads(step, k, end, k == 2 ? 1 : 0));
    answer[k] = s.awaitAnswer(step, k, answerTimeout);
    if (!answer[k]) {
      c.allAnswered = false;
      c.answerDetail = "no answer to step " + std::to_string(n) + ", iteration " +
                       std::to_string(k) + " within " + fmt(options_.answerTimeout_s, 0) + " s";
      return;
    }
    const auto problem = answerProblem(*answer[k], runId, bodies_, step, k, end);
    if (!problem.empty() && c.wellFormed) {
      c.wellFormed = false;
      c.formDetail =
          "step " + std::to_string(n) + ", iteration " + std::to_string(k) + ": " + problem;
    }
    if (k == 1 && !bitEqual(*answer[0], *answer[1]) && c.redoIdentical) {
      c.redoIdentical = false;
      c.redoDetail =
          "step " + std::to_string(n) +
          ": iteration 1 (same loads as 0, from the checkpoint) differs from iteration 0";
    }
  }
  if (n == 0) {
    // A duplicate request must not be answered again.
    s.sendLoads(s.makeLoads(step, 1, end, 0));
    s.listen(milliseconds(500));
  }
  s.acceptStep(step, dt_);
  checkAcceptChannels(s, n, c);
}

void ConformanceDriver::checkAcceptChannels(CouplerSession& s, int n, MainSessionChecks& c) {
  const auto step = static_cast<std::uint32_t>(n);
  const double end = (n + 1) * dt_;
  const auto ch = s.awaitChannels(step, ms(options_.answerTimeout_s));
  if (!ch) {
    c.channelsOk = false;
    c.channelDetail = "no ChannelSample for accepted step " + std::to_string(n);
  } else if (ch->values().size() != s.catalogSize() || ch->header().iteration() != 0 ||
             std::abs(ch->header().time_s() - end) > 1e-9 * std::max(1.0, end)) {
    c.channelsOk = false;
    c.channelDetail = "step " + std::to_string(n) + ": " + std::to_string(ch->values().size()) +
                      " values (catalog " + std::to_string(s.catalogSize()) + "), iteration " +
                      std::to_string(ch->header().iteration()) + ", time_s " +
                      std::to_string(ch->header().time_s());
  }
}

void ConformanceDriver::recordAnswersOnce(const CouplerSession& s, int steps,
                                          const MainSessionChecks& c) {
  int duplicates = 0, expected = 0, got = 0;
  for (const auto& [key, count] : s.answerCounts()) {
    got += count;
    if (count > 1) ++duplicates;
  }
  expected = c.allAnswered ? 3 * steps : got;
  const bool once = c.allAnswered && duplicates == 0 && got == expected;
  report_.record("answers-once", once,
                 !c.allAnswered ? c.answerDetail
                 : once         ? std::to_string(got) + " answers to " + std::to_string(expected) +
                              " requests over " + std::to_string(steps) +
                              " steps, a duplicate request ignored"
                        : std::to_string(got) + " answers to " + std::to_string(expected) +
                              " requests, " + std::to_string(duplicates) + " answered twice");
}

void ConformanceDriver::recordAnswerChecks(const CouplerSession& s, const MainSessionChecks& c) {
  report_.record("answer-form", c.wellFormed,
                 c.wellFormed ? "run id, step, iteration, time t_n + dt, " +
                                    std::to_string(bodies_) + " bodies in order, finite values"
                              : c.formDetail);
  report_.record(
      "redo-bit-identical", c.redoIdentical,
      c.redoIdentical ? "iteration 1 = iteration 0 bit for bit in every step" : c.redoDetail);
  report_.record("accept-channels", c.channelsOk,
                 c.channelsOk ? "one ChannelSample per ACCEPT_STEP with the catalog's " +
                                    std::to_string(s.catalogSize()) + " values"
                              : c.channelDetail);
}

void ConformanceDriver::recordFinish(CouplerSession& s) {
  const auto exit = s.awaitExit(milliseconds(10000));
  const bool finishedSeen = s.awaitState(msg::STATE_FINISHED, milliseconds(200)).has_value();
  const bool exit0 = exit && !exit->signalled && exit->code == 0;
  report_.record("finish", exit0 && finishedSeen,
                 !exit ? "still running 10 s after FINISH"
                       : std::string(exit->signalled ? "killed by signal " : "exit ") +
                             std::to_string(exit->code) +
                             (finishedSeen ? ", FINISHED seen" : ", no FINISHED status"));
}

void ConformanceDriver::abortSession() {
  CouplerSession s(setup("abort"));
  if (!bringUp(s, false)) {
    report_.record("abort", false, "the node did not come up for the ABORT session");
    return;
  }
  s.sendInitialLoads();
  s.beginStep(0, dt_);
  s.sendLoads(s.makeLoads(0, 0, dt_, 0));
  const bool answered = s.awaitAnswer(0, 0, ms(options_.answerTimeout_s)).has_value();
  s.abort("conformance test: ABORT after step 0, iteration 0");
  const auto exit = s.awaitExit(milliseconds(10000));
  const bool abortedSeen = s.awaitState(msg::STATE_ABORTED, milliseconds(200)).has_value();
  const bool ok = answered && exit && !exit->signalled && exit->code != 0 && abortedSeen;
  report_.record("abort", ok,
                 !answered ? "no answer to step 0 before the ABORT"
                 : !exit   ? "still running 10 s after ABORT"
                           : std::string(exit->signalled ? "killed by signal " : "exit ") +
                               std::to_string(exit->code) +
                               (abortedSeen ? ", ABORTED seen" : ", no ABORTED status"));
}

void ConformanceDriver::malformedSession(const std::string& what) {
  const std::string name = "reject-" + what;
  CouplerSession s(setup(what));
  if (!bringUp(s, false)) {
    report_.record(name, false, "the node did not come up");
    return;
  }
  s.sendInitialLoads();
  s.beginStep(0, dt_);
  msg::AeroLoads bad = s.makeLoads(0, 0, dt_, 0);
  if (what == "body-count") bad.bodies().pop_back();
  if (what == "nan") bad.bodies().front().force()[2] = std::nan("");
  if (what == "time") bad.header().time_s(dt_ * 3.5);
  s.sendLoads(bad);
  const auto error = s.awaitState(msg::STATE_ERROR, milliseconds(10000));
  s.listen(milliseconds(300));
  const bool answered = s.answerCounts().count({0u, 0u}) != 0;
  const auto early = s.exitIfEnded();
  const bool crashed = early && early->signalled;
  s.abort("conformance test: the node rejected a malformed sample");
  const auto exit = s.awaitExit(milliseconds(20000));
  const bool cleanExit = exit && !exit->signalled && exit->code != 0;
  const bool ok = error && !error->message.empty() && !answered && !crashed && cleanExit;
  std::string detail;
  if (!error)
    detail = "no ERROR status within 10 s";
  else if (error->message.empty())
    detail = "ERROR status without a message";
  else
    detail = "ERROR '" + error->message.substr(0, 160) + "'";
  if (answered) detail += "; but the malformed sample was answered";
  if (crashed) detail += "; the node crashed (signal " + std::to_string(early->code) + ")";
  if (!exit)
    detail += "; still running 20 s after ABORT";
  else
    detail += std::string(exit->signalled ? "; killed by signal " : "; exit ") +
              std::to_string(exit->code);
  report_.record(name, ok, detail);
}

void ConformanceDriver::checkpointSession() {
  const auto timeout = ms(options_.answerTimeout_s);
  SessionSetup first = setup("checkpoint");
  first.checkpointDir = options_.logDir + "/checkpoints-" + runPrefix_;
  std::optional<msg::CheckpointReport> saved;
  std::optional<msg::BodyKinematics> before, after;
  std::string detail;
  const auto step = [&](CouplerSession& s, std::uint32_t n) {
    s.beginStep(n, dt_);
    s.sendLoads(s.makeLoads(n, 0, (n + 1) * dt_, static_cast<int>(n % 2)));
    auto a = s.awaitAnswer(n, 0, timeout);
    if (a) s.acceptStep(n, dt_);
    return a;
  };
  {
    CouplerSession s(first);
    if (!bringUp(s, false)) {
      report_.record("checkpoint-restore", false, "the node did not come up");
      return;
    }
    s.sendInitialLoads();
    if (step(s, 0) && step(s, 1)) {
      s.checkpoint(1, 2 * dt_, dt_);
      saved = s.awaitCheckpoint(1, timeout);
      if (saved && saved->ok()) before = step(s, 2);
    }
    s.finish(before ? 3 : 2, 3 * dt_);
    s.awaitExit(milliseconds(10000));
  }
  if (!saved || !saved->ok()) {
    report_.record("checkpoint-restore", false,
                   !saved ? "no CheckpointReport for CHECKPOINT of step 1 within " +
                                fmt(options_.answerTimeout_s, 0) + " s"
                          : "CheckpointReport ok = false: " + saved->message().to_string());
    return;
  }
  if (!before) {
    report_.record("checkpoint-restore", false, "no answer to step 2 after the checkpoint");
    return;
  }
  SessionSetup second = setup("restore");
  second.checkpointDir = first.checkpointDir;
  second.restart = true;
  second.restartStep = 1;
  second.restartChecksum = saved->checksum();
  {
    CouplerSession s(second);
    if (bringUp(s, false)) after = step(s, 2);
    if (!after && !s.statusHistory().empty()) detail = s.statusHistory().back().message;
    s.finish(after ? 3 : 2, 3 * dt_);
    s.awaitExit(milliseconds(10000));
  }
  const bool same = after && bitEqual(*before, *after);
  report_.record("checkpoint-restore", same,
                 !after ? "a node restored from the checkpoint did not answer step 2: " + detail
                 : same ? "state of step 1 saved (" + std::to_string(saved->size_bytes()) +
                              " B) and restored in a new process: step 2 bit for bit the same"
                        : "a node restored from the checkpoint of step 1 answers step 2 "
                          "differently");
}

bool ConformanceDriver::run() {
  mainSession();
  abortSession();
  checkpointSession();
  for (const char* what : {"body-count", "nan", "time"}) malformedSession(what);
  return report_.allPassed();
}

}  // namespace railcosim::conformance
