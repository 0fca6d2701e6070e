#include "common/config/CaseOverrides.hpp"

#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/config/CaseDocument.hpp"
#include "common/config/ConfigError.hpp"
#include "common/config/Excerpt.hpp"
#include "common/config/YamlStructureCheck.hpp"

namespace railcosim::config {

std::string applyOverrides(const std::string& yamlText, const std::string& sourceName,
                           const std::vector<std::string>& overrides) {
  if (overrides.empty()) return yamlText;
  // Validate the base text first (syntax, duplicates) so its errors keep their line numbers.
  CaseDocument::fromText(yamlText, sourceName);
  YAML::Node root = YAML::Load(yamlText);
  for (const auto& ov : overrides) {
    const auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError("--set " + ov + ": expected KEY.PATH=VALUE, e.g. run.dt_s=0.001");
    }
    const std::string path = ov.substr(0, eq);
    const std::string valueText = ov.substr(eq + 1);
    YAML::Node value;
    YamlStructureCheck::run(valueText, "--set " + quoted(ov));
    try {
      value = YAML::Load(valueText);
    } catch (const YAML::Exception& e) {
      throw ConfigError("--set " + ov + ": value is not valid YAML: " + e.msg);
    }
    std::vector<std::string> parts;
    std::stringstream ss(path);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    YAML::Node n = root;
    std::string walked;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      walked += (i ? "." : "") + parts[i];
      YAML::Node next = n[parts[i]];
      if (!next.IsDefined() || next.IsNull()) {
        // A new section; the readers' strict key checks still reject misspelt paths.
        n[parts[i]] = YAML::Node(YAML::NodeType::Map);
        next = n[parts[i]];
      } else if (!next.IsMap()) {
        throw ConfigError("--set " + ov + ": '" + walked + "' is a value, not a section");
      }
      n.reset(next);
    }
    n[parts.back()] = value;
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace railcosim::config
