#pragma once

#include <memory>
#include <string>

#include "dynamics_node/core/profiles/Profile.hpp"

namespace railcosim::dynamics::profiles {

/// Builds profiles from a user-facing name: a built-in name or the path of a point file.
class ProfileCatalog {
 public:
  /// "s1002" or a point file path. Throws std::invalid_argument listing what is allowed.
  static std::unique_ptr<Profile> wheel(const std::string& nameOrPath);
  /// "60e1", "uic60" or "chn60" (same head) or a point file path.
  static std::unique_ptr<Profile> rail(const std::string& nameOrPath);
  /// Whether nameOrPath is one of the built-in names (not a file).
  static bool isBuiltIn(const std::string& nameOrPath, bool wheel);
};

}  // namespace railcosim::dynamics::profiles
