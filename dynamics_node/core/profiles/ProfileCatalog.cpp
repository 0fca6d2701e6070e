#include "dynamics_node/core/profiles/ProfileCatalog.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>

#include "dynamics_node/core/profiles/PointProfile.hpp"
#include "dynamics_node/core/profiles/Rail60E1.hpp"
#include "dynamics_node/core/profiles/S1002Wheel.hpp"

namespace railcosim::dynamics::profiles {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool fileExists(const std::string& path) {
  return static_cast<bool>(std::ifstream(path));
}

}  // namespace

bool ProfileCatalog::isBuiltIn(const std::string& nameOrPath, bool wheel) {
  const std::string l = lower(nameOrPath);
  return wheel ? l == "s1002" : (l == "60e1" || l == "uic60" || l == "chn60");
}

std::unique_ptr<Profile> ProfileCatalog::wheel(const std::string& nameOrPath) {
  if (lower(nameOrPath) == "s1002") return std::make_unique<S1002Wheel>();
  if (fileExists(nameOrPath)) {
    return std::make_unique<PointProfile>(PointProfile::fromFile(nameOrPath));
  }
  throw std::invalid_argument("wheel profile '" + nameOrPath +
                              "': not a built-in profile (allowed: s1002) and not a readable "
                              "point file");
}

std::unique_ptr<Profile> ProfileCatalog::rail(const std::string& nameOrPath) {
  const std::string l = lower(nameOrPath);
  if (l == "60e1" || l == "uic60" || l == "chn60") return std::make_unique<Rail60E1>();
  if (fileExists(nameOrPath)) {
    return std::make_unique<PointProfile>(PointProfile::fromFile(nameOrPath));
  }
  throw std::invalid_argument("rail profile '" + nameOrPath +
                              "': not a built-in profile (allowed: 60e1, uic60, chn60) and not a "
                              "readable point file");
}

}  // namespace railcosim::dynamics::profiles
