#pragma once

#include <string>

#include "conformance/CheckReport.hpp"
#include "conformance/CouplerSession.hpp"
#include "conformance/MainSessionChecks.hpp"

namespace railcosim::conformance {

struct DriverOptions {
  std::string nodeCommand;        ///< the dynamics-role executable and its own options
  std::string caseFile;           ///< a small case the node accepts
  int domain = -1;                ///< DDS domain; -1 = random in 1..200
  std::string transport = "shm";  ///< shm | udp | ds
  std::string discoveryServer = "127.0.0.1:11811";
  std::string logDir;              ///< node logs (one per session)
  int steps = 3;                   ///< steps of the main session (at most the case's)
  double startupTimeout_s = 30.0;  ///< node READY
  double answerTimeout_s = 20.0;   ///< one answer
  std::string security;            ///< DDS-Security folder: the driver is "coupler", the node
                                   ///< gets --security (identity: its role); empty = plain
};

/// The conformance test of a dynamics-role executable (docs/writing-a-node.md): five sessions,
/// each a fresh process of the node with the driver as its coupler --
///   main:  joins, READY with catalog/initial state, heartbeat while idle and computing, answers
///          (n, 0), redo (n, 1) with identical loads (bit-identical answer), (n, 2) with others,
///          a duplicate request ignored, every (step, iteration) answered exactly once, channels
///          on ACCEPT_STEP, FINISH -> FINISHED and exit 0;
///   abort: ABORT after a step -> ABORTED and a non-zero exit;
///   three malformed samples (wrong body count, NaN, wrong time) -> ERROR status with a message,
///          no answer, no crash, and a non-zero exit after ABORT.
class ConformanceDriver {
 public:
  ConformanceDriver(DriverOptions options, CheckReport& report);
  /// Runs every check; returns true if all passed.
  bool run();

 private:
  SessionSetup setup(const std::string& tag) const;
  /// Starts a session and brings the node to READY; records join/ready checks if `record`.
  bool bringUp(CouplerSession& s, bool record);
  void mainSession();
  /// One step n of the main session: iterations 0, 1 (the redo) and 2, a duplicate request in
  /// step 0, ACCEPT_STEP and its channels; stops at the first missing answer.
  void mainStep(CouplerSession& s, const std::string& runId, int n, MainSessionChecks& c);
  void checkAcceptChannels(CouplerSession& s, int n, MainSessionChecks& c);
  /// answers-once, after every step (steps of them) has been sent.
  void recordAnswersOnce(const CouplerSession& s, int steps, const MainSessionChecks& c);
  /// answer-form, redo-bit-identical and accept-channels.
  void recordAnswerChecks(const CouplerSession& s, const MainSessionChecks& c);
  /// finish: exit 0 and FINISHED after FINISH.
  void recordFinish(CouplerSession& s);
  void abortSession();
  /// CHECKPOINT after step 1, then a second node restored from it must answer step 2 as the
  /// first did, bit for bit.
  void checkpointSession();
  void malformedSession(const std::string& what);

  DriverOptions options_;
  CheckReport& report_;
  std::string caseText_;
  std::size_t bodies_ = 0;
  double dt_ = 0.0;
  int caseSteps_ = 0;
  std::string runPrefix_;
};

}  // namespace railcosim::conformance
