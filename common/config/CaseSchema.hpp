#pragma once

#include <string>
#include <vector>

#include "common/config/CaseKey.hpp"

namespace railcosim::config {

/// The one declaration of the case sections every node reads: `run`, `train` (with the body
/// names of `train.cars`), `tunnel`, `coupling`, `launch`, and the set of top-level sections.
/// Each quantity has one name and one set of bounds here; a node that needs a tighter limit
/// checks it explicitly after reading, with a message that names the node and why.
class CaseSchema {
 public:
  /// The top-level sections a case may have (others are unknown keys).
  static const std::vector<std::string>& sections();
  /// All keys, in document order.
  static const std::vector<CaseKey>& keys();
  /// The key at `path` ("run.dt_s", "train.cars[].length_m"); nullptr if the schema has none.
  static const CaseKey* find(const std::string& path);
  /// docs/case-format.md's schema part, generated from keys() (a test keeps the file equal).
  static std::string markdown();
};

}  // namespace railcosim::config
