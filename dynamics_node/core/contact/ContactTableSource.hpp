#pragma once

#include <memory>

#include "dynamics_node/core/contact/ContactGeometry.hpp"
#include "dynamics_node/core/contact/ContactTable.hpp"
#include "dynamics_node/core/contact/HertzContact.hpp"

namespace railcosim::dynamics::contact {

/// Where a contact table comes from, so that the physics core can take one that was stored by
/// an earlier run without doing file I/O itself (vehicle::WheelRailSetup asks it; the start-up
/// cache dynamics_node/io/ContactTableCache implements it). An implementation returns a table
/// whose lookups are bit-identical to ContactTable(geometry, material, grid).
class ContactTableSource {
 public:
  virtual ~ContactTableSource() = default;
  virtual std::unique_ptr<ContactTable> table(const ContactGeometry& geometry,
                                              const ElasticMaterial& material,
                                              const ContactTableGrid& grid) const = 0;
};

}  // namespace railcosim::dynamics::contact
