#pragma once

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "Railcosim.h"
#include "monitor/NodeTable.hpp"
#include "monitor/TimedReader.hpp"

namespace railcosim::monitor {

/// The state `top` shows of one run: progress from the coupling reports, per-car loads and
/// motions, node states. Fed by TopCommand from the main thread; render() makes the text.
///
/// With a run-id pattern the view follows the first run whose coupler it hears from.
class TopView {
 public:
  TopView(std::string runPattern, int domain);

  /// Which run a sample of runId belongs to: false if it is another run than the one followed.
  /// A coupling report or a coupler status picks the run when none is followed yet.
  bool accept(const std::string& runId, bool fromCoupler);

  void onCase(const msg::CaseDescription& c);
  void onReport(const Timed<msg::CouplingReport>& r);
  void onLoads(const msg::AeroLoads& loads);
  void onSolved(const msg::BodyKinematics& k);
  void onApplied(const msg::BodyKinematics& k);
  void setNodes(std::vector<NodeRow> rows) { nodes_ = std::move(rows); }

  /// A coupling report has come in.
  bool hasData() const { return last_.has_value(); }
  /// The coupler has finished or aborted.
  bool runEnded() const;
  const std::string& run() const { return run_; }

  std::string render(SystemTime now) const;

 private:
  std::string bodyName(std::size_t i) const;
  const NodeRow* coupler() const;
  /// The lines of the last coupling report: progress, speed, iterations, residuals, wall times.
  std::string progressText(const NodeRow* coupler, SystemTime now) const;
  /// The per-car loads table (or that none came yet).
  std::string loadsText() const;
  /// The per-car motions table, solved kinematics before applied (or that none came yet).
  std::string motionsText() const;

  std::string pattern_;
  bool fixedRun_;
  int domain_;
  std::string run_;
  std::string caseName_;
  std::vector<std::string> bodies_;
  std::optional<msg::CouplingReport> last_;
  struct Mark {
    SystemTime written;
    std::uint32_t step;
    double time_s;
  };
  std::deque<Mark> marks_;            ///< recent reports, for steps/s and ETA
  std::deque<std::uint32_t> recent_;  ///< iterations of the last reports
  std::size_t reports_ = 0;
  unsigned long long iterations_ = 0;
  std::size_t notConverged_ = 0;
  std::optional<msg::AeroLoads> loads_;
  std::optional<msg::BodyKinematics> solved_;
  std::optional<msg::BodyKinematics> applied_;
  std::vector<NodeRow> nodes_;
};

}  // namespace railcosim::monitor
