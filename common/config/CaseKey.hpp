#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/config/Bounds.hpp"

namespace railcosim::config {

/// One key of the case schema (CaseSchema): its full YAML path, type, allowed values, default
/// and meaning. Readers never state bounds or defaults themselves for a schema key; they ask
/// ConfigNode for the key by name and ConfigNode looks the rest up here, so every node reads a
/// shared key the same way and docs/case-format.md is printed from the same declarations.
struct CaseKey {
  enum class Kind { Number, Integer, Bool, String, Enum, Section, List };

  std::string path;  ///< "run.timeouts.startup_s"; list entries as "train.cars[].name"
  Kind kind = Kind::Number;
  Bounds bounds;                     ///< Number
  std::int64_t minInt = 0;           ///< Integer; List: fewest entries
  std::int64_t maxInt = 0;           ///< Integer; List: most entries
  std::vector<std::string> allowed;  ///< Enum
  bool required = false;
  double defaultNumber = 0.0;
  std::int64_t defaultInt = 0;
  bool defaultBool = false;
  std::string defaultString;  ///< String, Enum
  std::string defaultNote;  ///< docs text when the default is not a plain value ("mode-dependent")
  std::string meaning;      ///< one line for the docs
  std::string usedBy;       ///< nodes that need it (docs), e.g. "fluid, dynamics"

  /// "number in (0, 1]", "one of none, implicit", "true or false", ...
  std::string typeText() const;
  /// "required", the default value, or defaultNote.
  std::string defaultText() const;
};

}  // namespace railcosim::config
