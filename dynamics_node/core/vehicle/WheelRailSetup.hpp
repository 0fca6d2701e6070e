#pragma once

#include <memory>

#include "dynamics_node/core/contact/ContactGeometry.hpp"
#include "dynamics_node/core/contact/ContactTable.hpp"
#include "dynamics_node/core/contact/ContactTableSource.hpp"
#include "dynamics_node/core/contact/WheelRailContact.hpp"
#include "dynamics_node/core/profiles/Profile.hpp"
#include "dynamics_node/core/vehicle/TrainSpec.hpp"

namespace railcosim::dynamics::vehicle {

/// The wheel–rail contact objects of one wheel/rail pair, built once (the table takes about a
/// second) and shared by the models that use the same pair: profiles → ContactGeometry →
/// ContactTable → WheelRailContact (docs/contact.md §6). Both wheels use the same profile pair.
/// The table comes from `tableSource` (the start-up cache, docs/contact.md §3) when one is given,
/// else it is built here; the source is only used during construction.
class WheelRailSetup {
 public:
  explicit WheelRailSetup(const WheelRailSpec& spec,
                          const contact::ContactTableSource* tableSource = nullptr);
  WheelRailSetup(const WheelRailSetup&) = delete;
  WheelRailSetup& operator=(const WheelRailSetup&) = delete;

  const contact::ContactGeometry& geometry() const { return *geometry_; }
  const contact::ContactTable& table() const { return *table_; }
  const contact::WheelRailContact& contact() const { return *contact_; }
  const WheelRailSpec& spec() const { return spec_; }

 private:
  WheelRailSpec spec_;
  std::unique_ptr<profiles::Profile> wheel_, rail_;
  std::unique_ptr<contact::ContactGeometry> geometry_;
  std::unique_ptr<contact::ContactTable> table_;
  std::unique_ptr<contact::WheelRailContact> contact_;
};

}  // namespace railcosim::dynamics::vehicle
