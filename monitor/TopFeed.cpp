#include "monitor/TopFeed.hpp"

#include <utility>

#include "common/dds/TopicNames.hpp"

namespace railcosim::monitor {

namespace topic = dds::topic;
using dds::TopicKind;

TopFeed::TopFeed(dds::Participant& p)
    : nodes_(p),
      cases_(p, topic::kCase, TopicKind::Case),
      reports_(p, topic::kCoupling, TopicKind::Durable),
      loads_(p, topic::kLoadsApplied, TopicKind::Data, Delivery::BestEffort),
      solved_(p, topic::kKinematicsSolved, TopicKind::Data, Delivery::BestEffort),
      applied_(p, topic::kKinematicsApplied, TopicKind::Data, Delivery::BestEffort) {}

void TopFeed::poll(TopView& view) {
  nodes_.poll();
  for (const auto& n : nodes_.rows()) {
    if (n.role == msg::ROLE_COUPLER) view.accept(n.runId, true);
  }
  takeReports(view);
  takeCases(view);
  takeData(view);
  updateNodes(view);
}

void TopFeed::takeReports(TopView& view) {
  for (auto& r : reports_.takeAll()) {
    if (view.accept(r.sample.header().run_id().to_string(), true)) {
      // The coupler timed the solvers it waited for: those nodes take part in the run, even
      // if this monitor has not discovered them yet (a loaded machine).
      expectDynamics_ = expectDynamics_ || r.sample.wall_dynamics_s() > 0.0;
      expectFluid_ = expectFluid_ || r.sample.wall_fluid_s() > 0.0;
      view.onReport(r);
    }
  }
}

void TopFeed::takeCases(TopView& view) {
  for (auto& c : cases_.takeAll()) unassignedCases_.push_back(std::move(c.sample));
  for (auto it = unassignedCases_.begin(); it != unassignedCases_.end();) {
    const std::string run = it->header().run_id().to_string();
    if (view.run().empty()) {
      ++it;
    } else {
      if (view.accept(run, false)) view.onCase(*it);
      it = unassignedCases_.erase(it);
    }
  }
}

void TopFeed::takeData(TopView& view) {
  for (const auto& s : loads_.takeAll()) {
    if (view.accept(s.sample.header().run_id().to_string(), false)) view.onLoads(s.sample);
  }
  for (const auto& s : solved_.takeAll()) {
    if (view.accept(s.sample.header().run_id().to_string(), false)) {
      view.onSolved(s.sample);
      expectDynamics_ = true;
    }
  }
  for (const auto& s : applied_.takeAll()) {
    if (view.accept(s.sample.header().run_id().to_string(), false)) {
      view.onApplied(s.sample);
      expectFluid_ = true;
    }
  }
}

void TopFeed::updateNodes(TopView& view) {
  std::vector<NodeRow> rows;
  haveDynamics_ = false;
  haveFluid_ = false;
  for (const auto& n : nodes_.rows()) {
    if (n.runId == view.run() || n.role == msg::ROLE_MONITOR) rows.push_back(n);
    if (n.runId == view.run()) {
      haveDynamics_ = haveDynamics_ || n.role == msg::ROLE_DYNAMICS;
      haveFluid_ = haveFluid_ || n.role == msg::ROLE_FLUID;
    }
  }
  view.setNodes(std::move(rows));
}

}  // namespace railcosim::monitor
