#pragma once

#include <string>

#include "common/config/CaseDocument.hpp"
#include "common/config/ConfigNode.hpp"
#include "common/config/SharedCase.hpp"

namespace railcosim::config {

/// Reads and validates the shared sections (CaseSchema): `run`, `train` (every key, every car:
/// unknown keys inside `train.cars[]` are errors too), `tunnel`, `coupling`, `launch`, and the
/// top-level section names. Every node calls it, so a shared key is accepted or refused alike
/// everywhere; node sections (`fluid`, `dynamics`, `verification`, `nodes`) are left to their
/// readers.
class SharedCaseReader {
 public:
  static SharedCase read(const CaseDocument& document);
  static SharedCase read(const ConfigNode& root, const std::string& source);

  /// A node's own requirement on a shared key that the schema leaves optional: throws
  /// "SECTION.KEY: missing required key 'KEY' (NODE needs it: WHY)" when `value` is empty.
  /// `section` is the key's mapping (root.child("train"), a car of train.cars, ...).
  static double require(const std::optional<double>& value, const ConfigNode& section,
                        const std::string& key, const std::string& node, const std::string& why);
};

}  // namespace railcosim::config
