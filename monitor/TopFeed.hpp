#pragma once

#include <vector>

#include "Railcosim.h"
#include "monitor/NodeTable.hpp"
#include "monitor/TimedReader.hpp"
#include "monitor/TopView.hpp"

namespace railcosim::monitor {

/// The readers behind `top` and what their samples tell a TopView: poll() takes every new
/// status, coupling report, case, load and kinematics sample, lets the view pick its run and
/// records which solver roles the run has, for TopCommand --once.
class TopFeed {
 public:
  explicit TopFeed(dds::Participant& participant);

  /// Takes the new samples of every reader into view, then gives it the node rows of its run.
  void poll(TopView& view);
  /// Every solver node the run's data says takes part (a dynamics node writes kinematics/solved;
  /// the coupler writes kinematics/applied only to a fluid node; the coupling report times each
  /// solver the coupler waited for) has a row in the node table.
  bool nodesComplete() const {
    return (!expectDynamics_ || haveDynamics_) && (!expectFluid_ || haveFluid_);
  }

 private:
  void takeReports(TopView& view);
  void takeCases(TopView& view);
  void takeData(TopView& view);
  void updateNodes(TopView& view);

  NodeTable nodes_;
  TimedReader<msg::CaseDescription> cases_;
  TimedReader<msg::CouplingReport> reports_;
  TimedReader<msg::AeroLoads> loads_;
  TimedReader<msg::BodyKinematics> solved_;
  TimedReader<msg::BodyKinematics> applied_;
  std::vector<msg::CaseDescription> unassignedCases_;  ///< seen before the run was chosen
  bool expectDynamics_ = false, expectFluid_ = false;
  bool haveDynamics_ = false, haveFluid_ = false;
};

}  // namespace railcosim::monitor
