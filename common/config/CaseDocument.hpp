#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "common/config/ConfigNode.hpp"

namespace railcosim::config {

/// A parsed case file. Parsing rejects YAML syntax errors, duplicate keys anywhere in the
/// document (yaml-cpp would silently keep the first) and a top level that is not a mapping.
class CaseDocument {
 public:
  /// Reads and parses a file; throws ConfigError naming the file on any problem. A top-level
  /// `extends: base.yaml` (or a list) deep-merges the named files (relative to this one) under it.
  /// `what` names the file's role in messages ("case file", "vehicle file").
  static CaseDocument fromFile(const std::string& path, const std::string& what = "case file");
  /// Parses text; sourceName is used in messages.
  static CaseDocument fromText(const std::string& text, const std::string& sourceName);

  /// The top-level mapping. Each call gives a fresh key tracker.
  ConfigNode root() const;
  const std::string& text() const { return text_; }
  const std::string& sourceName() const { return source_; }

 private:
  CaseDocument(std::string text, std::string source, YAML::Node root);
  std::string text_;
  std::string source_;
  YAML::Node root_;
};

}  // namespace railcosim::config
