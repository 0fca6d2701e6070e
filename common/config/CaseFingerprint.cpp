#include "common/config/CaseFingerprint.hpp"

#include <cstdio>

#include <yaml-cpp/yaml.h>

#include "common/config/ConfigError.hpp"
#include "common/core/Checksum.hpp"

namespace railcosim::config {
namespace {

void flatten(const YAML::Node& n, const std::string& path,
             std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      flatten(kv.second, path.empty() ? key : path + "." + key, out);
    }
  } else if (n.IsSequence()) {
    out[path] = "[" + std::to_string(n.size()) + " entries]";
    for (std::size_t i = 0; i < n.size(); ++i)
      flatten(n[i], path + "[" + std::to_string(i) + "]", out);
  } else if (n.IsScalar()) {
    out[path] = n.Scalar();
  } else {
    out[path] = "~";
  }
}

}  // namespace

CaseFingerprint::CaseFingerprint(const std::string& yamlText, const std::string& source) {
  try {
    flatten(YAML::Load(yamlText), "", values_);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": " + e.what());
  }
}

std::string CaseFingerprint::hash(const std::set<std::string>& ignored) const {
  std::string all;
  for (const auto& [k, v] : values_) {
    if (ignored.count(k) != 0) continue;
    all += k + '=' + v + '\n';
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(core::checksum64(all)));
  return buf;
}

std::vector<std::string> CaseFingerprint::differences(const CaseFingerprint& other,
                                                      const std::set<std::string>& ignored) const {
  std::vector<std::string> out;
  const auto shown = [](const std::string& v) {
    return v.size() > 40 ? v.substr(0, 37) + "..." : v;
  };
  for (const auto& [k, v] : values_) {
    if (ignored.count(k) != 0) continue;
    const auto it = other.values_.find(k);
    if (it == other.values_.end()) {
      out.push_back(k + " (" + shown(v) + " -> removed)");
    } else if (it->second != v) {
      out.push_back(k + " (" + shown(v) + " -> " + shown(it->second) + ")");
    }
  }
  for (const auto& [k, v] : other.values_) {
    if (ignored.count(k) == 0 && values_.count(k) == 0)
      out.push_back(k + " (added: " + shown(v) + ")");
  }
  return out;
}

}  // namespace railcosim::config
