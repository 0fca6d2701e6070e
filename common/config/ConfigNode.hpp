#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/config/Bounds.hpp"
#include "common/config/CaseKey.hpp"
#include "common/config/ConfigError.hpp"

namespace railcosim::config {

/// A mapping or value of a case file, with its YAML path ("coupling.iqn_ils.max_columns") and
/// source position, so every error says where and what is allowed.
///
/// Every key read through a ConfigNode (present or not) is recorded; finish() then rejects any
/// other key of the mapping as unknown, listing the allowed ones. Use ignore() for sections that
/// belong to another node. Values must be validated through the typed getters, which check type
/// and range and throw ConfigError.
class ConfigNode {
 public:
  ConfigNode(YAML::Node node, std::string path, std::string source);

  const std::string& path() const { return path_; }
  /// "file:line:column" of this node.
  std::string where() const;

  bool has(const std::string& key) const;
  /// The keys of this mapping, in document order, each with whether its value is a mapping
  /// (one pass, no lookups; not marked as read).
  std::vector<std::pair<std::string, bool>> entries() const;
  /// Marks keys as allowed without reading them (sections owned by other nodes).
  void ignore(std::initializer_list<std::string> keys) const;

  /// A required sub-mapping.
  ConfigNode child(const std::string& key) const;
  std::optional<ConfigNode> optionalChild(const std::string& key) const;
  /// A required sequence of mappings.
  std::vector<ConfigNode> childList(const std::string& key, std::size_t minSize = 1,
                                    std::size_t maxSize = 1000000) const;

  double getDouble(const std::string& key, const Bounds& bounds) const;
  double getDouble(const std::string& key, const Bounds& bounds, double fallback) const;
  std::int64_t getInt(const std::string& key, std::int64_t min, std::int64_t max) const;
  std::int64_t getInt(const std::string& key, std::int64_t min, std::int64_t max,
                      std::int64_t fallback) const;
  bool getBool(const std::string& key) const;
  bool getBool(const std::string& key, bool fallback) const;
  std::string getString(const std::string& key) const;
  std::string getString(const std::string& key, const std::string& fallback) const;
  /// A string that must be one of allowed.
  std::string getEnum(const std::string& key, const std::vector<std::string>& allowed) const;
  std::string getEnum(const std::string& key, const std::vector<std::string>& allowed,
                      const std::string& fallback) const;
  /// A sequence of numbers of the given length range, each within bounds.
  std::vector<double> getDoubleList(const std::string& key, const Bounds& bounds,
                                    std::size_t minSize, std::size_t maxSize) const;
  std::vector<double> getDoubleList(const std::string& key, const Bounds& bounds,
                                    std::size_t minSize, std::size_t maxSize,
                                    const std::vector<double>& fallback) const;

  /// Keys declared in CaseSchema (the shared sections): type, bounds and default come from the
  /// schema, so every node reads them alike. A key the schema does not declare is a programming
  /// error (std::logic_error).
  double number(const std::string& key) const;
  /// A schema number without a plain default: nullopt when absent.
  std::optional<double> optionalNumber(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string text(const std::string& key) const;
  std::string choice(const std::string& key) const;
  /// A schema section: required ones throw when absent, optional ones give nullopt.
  std::optional<ConfigNode> section(const std::string& key) const;
  std::vector<ConfigNode> list(const std::string& key) const;

  /// Throws if the mapping holds a key that was neither read nor ignored.
  void finish() const;

  /// Throws a ConfigError located at key (or at this node if the key is absent).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  YAML::Node value(const std::string& key) const;  // records key; throws if absent
  std::string keyPath(const std::string& key) const;
  std::string whereOf(const YAML::Node& n) const;
  [[noreturn]] void failAt(const YAML::Node& n, const std::string& path,
                           const std::string& what) const;
  const CaseKey& schemaKey(const std::string& key, CaseKey::Kind kind) const;
  double toDouble(const YAML::Node& n, const std::string& path, const Bounds& bounds) const;

  YAML::Node node_;
  std::string path_;
  std::string source_;
  std::shared_ptr<std::set<std::string>> read_;  // keys read or ignored, shared by copies
};

}  // namespace railcosim::config
