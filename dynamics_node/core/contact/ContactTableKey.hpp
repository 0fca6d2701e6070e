#pragma once

#include <string>

#include "dynamics_node/core/contact/ContactGeometry.hpp"
#include "dynamics_node/core/contact/ContactTable.hpp"
#include "dynamics_node/core/contact/HertzContact.hpp"

namespace railcosim::dynamics::contact {

/// The identity of a contact table, for storing it once per input set (the start-up cache,
/// docs/contact.md §3): a hash over everything ContactTable's numbers depend on. That is the
/// four profiles (name, range and z, dz/ds, d²z/ds² sampled every kProfileSample_mm over it, so
/// any change of a profile's shape or parameters shows), every WheelsetTrackParams field, the
/// material, the grid, ContactTable::kAlgorithmVersion, a digest of the contact and profile
/// sources (generated at build time), the compiler, the C library and the CPU features libm
/// dispatches on (together they decide the last bits). A missed input would give a stale table
/// silently: the structs are read field by field through structured bindings, so a new field fails
/// the build until it is hashed here.
class ContactTableKey {
 public:
  static constexpr double kProfileSample_mm = 0.01;

  /// 32 lower-case hex digits (two 64-bit FNV-1a lanes over inputs()).
  static std::string of(const ContactGeometry& geometry, const ElasticMaterial& material,
                        const ContactTableGrid& grid);
  /// The canonical byte string the key hashes (labelled fields, doubles as their exact bits).
  static std::string inputs(const ContactGeometry& geometry, const ElasticMaterial& material,
                            const ContactTableGrid& grid);
};

}  // namespace railcosim::dynamics::contact
