#include "common/config/ConfigNode.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/config/CaseSchema.hpp"
#include "common/config/Excerpt.hpp"

namespace railcosim::config {
namespace {

std::string joinKeys(const std::set<std::string>& keys) {
  std::ostringstream os;
  bool first = true;
  for (const auto& k : keys) {
    os << (first ? "" : ", ") << k;
    first = false;
  }
  return os.str();
}

std::string joinList(const std::vector<std::string>& items) {
  std::ostringstream os;
  for (std::size_t i = 0; i < items.size(); ++i) os << (i ? ", " : "") << items[i];
  return os.str();
}

std::string scalarText(const YAML::Node& n) {
  if (n.IsScalar()) return quoted(n.Scalar());
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  return "nothing (null)";
}

// Levenshtein distance, to suggest the key a typo meant.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string path, std::string source)
    : node_(std::move(node)),
      path_(std::move(path)),
      source_(std::move(source)),
      read_(std::make_shared<std::set<std::string>>()) {
  if (!node_.IsMap()) {
    failAt(node_, path_.empty() ? "(top level)" : path_,
           "expected a mapping of keys, got " + scalarText(node_));
  }
}

std::string ConfigNode::whereOf(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  std::ostringstream os;
  os << source_;
  if (m.line >= 0) os << ':' << (m.line + 1) << ':' << (m.column + 1);
  return os.str();
}

std::string ConfigNode::where() const {
  return whereOf(node_);
}

std::string ConfigNode::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigNode::failAt(const YAML::Node& n, const std::string& path,
                        const std::string& what) const {
  throw ConfigError(whereOf(n) + ": " + path + ": " + what);
}

void ConfigNode::fail(const std::string& key, const std::string& what) const {
  const YAML::Node n = node_[key];
  failAt(n.IsDefined() ? n : node_, keyPath(key), what);
}

bool ConfigNode::has(const std::string& key) const {
  read_->insert(key);
  const YAML::Node n = node_[key];
  // An explicit null (`key: ~`, `key:` with nothing after it) counts as present, so the typed
  // getters refuse it instead of silently taking the default.
  return n.IsDefined();
}

std::vector<std::pair<std::string, bool>> ConfigNode::entries() const {
  std::vector<std::pair<std::string, bool>> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    out.emplace_back(it->first.Scalar(), it->second.IsMap());
  }
  return out;
}

void ConfigNode::ignore(std::initializer_list<std::string> keys) const {
  for (const auto& k : keys) read_->insert(k);
}

YAML::Node ConfigNode::value(const std::string& key) const {
  read_->insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsDefined()) {
    std::string hint;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string other = it->first.Scalar();
      if (other != key && other.size() < 64 && editDistance(other, key) <= 2) {
        hint = " (is " + quoted(other) + " a typo?)";
      }
    }
    failAt(node_, keyPath(key), "missing required key '" + key + "'" + hint);
  }
  if (n.IsNull()) {
    failAt(n, keyPath(key),
           "no value (null); give a value or leave the key out to take its default");
  }
  return n;
}

ConfigNode ConfigNode::child(const std::string& key) const {
  const YAML::Node n = value(key);
  if (!n.IsMap()) failAt(n, keyPath(key), "expected a mapping of keys, got " + scalarText(n));
  return ConfigNode(n, keyPath(key), source_);
}

std::optional<ConfigNode> ConfigNode::optionalChild(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<ConfigNode> ConfigNode::childList(const std::string& key, std::size_t minSize,
                                              std::size_t maxSize) const {
  const YAML::Node n = value(key);
  if (!n.IsSequence()) failAt(n, keyPath(key), "expected a list, got " + scalarText(n));
  if (n.size() < minSize || n.size() > maxSize) {
    std::ostringstream os;
    os << "expected between " << minSize << " and " << maxSize << " entries, got " << n.size();
    failAt(n, keyPath(key), os.str());
  }
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.emplace_back(n[i], keyPath(key) + "[" + std::to_string(i) + "]", source_);
  }
  return out;
}

double ConfigNode::toDouble(const YAML::Node& n, const std::string& path,
                            const Bounds& bounds) const {
  if (!n.IsScalar()) failAt(n, path, "expected " + bounds.describe() + ", got " + scalarText(n));
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    failAt(n, path, "expected " + bounds.describe() + ", got " + scalarText(n));
  }
  if (!bounds.contains(v)) {
    std::ostringstream os;
    os << "value " << quoted(n.Scalar()) << " is out of range; allowed: " << bounds.describe();
    failAt(n, path, os.str());
  }
  return v;
}

double ConfigNode::getDouble(const std::string& key, const Bounds& bounds) const {
  return toDouble(value(key), keyPath(key), bounds);
}

double ConfigNode::getDouble(const std::string& key, const Bounds& bounds, double fallback) const {
  return has(key) ? getDouble(key, bounds) : fallback;
}

std::int64_t ConfigNode::getInt(const std::string& key, std::int64_t min, std::int64_t max) const {
  const YAML::Node n = value(key);
  std::ostringstream allowed;
  allowed << "an integer in [" << min << ", " << max << "]";
  if (!n.IsScalar())
    failAt(n, keyPath(key), "expected " + allowed.str() + ", got " + scalarText(n));
  std::int64_t v = 0;
  try {
    v = n.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    failAt(n, keyPath(key), "expected " + allowed.str() + ", got " + scalarText(n));
  }
  if (v < min || v > max) {
    failAt(n, keyPath(key),
           "value " + quoted(n.Scalar()) + " is out of range; allowed: " + allowed.str());
  }
  return v;
}

std::int64_t ConfigNode::getInt(const std::string& key, std::int64_t min, std::int64_t max,
                                std::int64_t fallback) const {
  return has(key) ? getInt(key, min, max) : fallback;
}

bool ConfigNode::getBool(const std::string& key) const {
  const YAML::Node n = value(key);
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  failAt(n, keyPath(key), "expected true or false, got " + scalarText(n));
}

bool ConfigNode::getBool(const std::string& key, bool fallback) const {
  return has(key) ? getBool(key) : fallback;
}

std::string ConfigNode::getString(const std::string& key) const {
  const YAML::Node n = value(key);
  if (!n.IsScalar() || n.Scalar().empty()) {
    failAt(n, keyPath(key), "expected a non-empty string, got " + scalarText(n));
  }
  constexpr std::size_t kMaxString = 4096;
  if (n.Scalar().size() > kMaxString) {
    failAt(n, keyPath(key),
           "string of " + std::to_string(n.Scalar().size()) + " characters; allowed: at most " +
               std::to_string(kMaxString));
  }
  for (const char ch : n.Scalar()) {
    if (static_cast<unsigned char>(ch) < 0x20) {
      failAt(n, keyPath(key), scalarText(n) + " holds a control character; allowed: plain text");
    }
  }
  return n.Scalar();
}

std::string ConfigNode::getString(const std::string& key, const std::string& fallback) const {
  return has(key) ? getString(key) : fallback;
}

std::string ConfigNode::getEnum(const std::string& key,
                                const std::vector<std::string>& allowed) const {
  const YAML::Node n = value(key);
  if (n.IsScalar()) {
    for (const auto& a : allowed) {
      if (n.Scalar() == a) return a;
    }
  }
  failAt(n, keyPath(key), scalarText(n) + " is not allowed; allowed: " + joinList(allowed));
}

std::string ConfigNode::getEnum(const std::string& key, const std::vector<std::string>& allowed,
                                const std::string& fallback) const {
  return has(key) ? getEnum(key, allowed) : fallback;
}

std::vector<double> ConfigNode::getDoubleList(const std::string& key, const Bounds& bounds,
                                              std::size_t minSize, std::size_t maxSize) const {
  const YAML::Node n = value(key);
  const std::string p = keyPath(key);
  if (!n.IsSequence()) failAt(n, p, "expected a list of numbers, got " + scalarText(n));
  if (n.size() < minSize || n.size() > maxSize) {
    std::ostringstream os;
    if (minSize == maxSize) {
      os << "expected exactly " << minSize << " numbers, got " << n.size();
    } else {
      os << "expected between " << minSize << " and " << maxSize << " numbers, got " << n.size();
    }
    failAt(n, p, os.str());
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(toDouble(n[i], p + "[" + std::to_string(i) + "]", bounds));
  }
  return out;
}

std::vector<double> ConfigNode::getDoubleList(const std::string& key, const Bounds& bounds,
                                              std::size_t minSize, std::size_t maxSize,
                                              const std::vector<double>& fallback) const {
  return has(key) ? getDoubleList(key, bounds, minSize, maxSize) : fallback;
}

namespace {

// "train.cars[2].name" -> "train.cars[].name"
std::string schemaPath(const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    out += path[i];
    if (path[i] == '[') {
      while (i + 1 < path.size() && path[i + 1] != ']') ++i;
    }
  }
  return out;
}

}  // namespace

const CaseKey& ConfigNode::schemaKey(const std::string& key, CaseKey::Kind kind) const {
  const std::string p = schemaPath(keyPath(key));
  const CaseKey* k = CaseSchema::find(p);
  if (k == nullptr || k->kind != kind) {
    throw std::logic_error("case schema: no key '" + p + "' of the kind asked for");
  }
  return *k;
}

double ConfigNode::number(const std::string& key) const {
  const CaseKey& k = schemaKey(key, CaseKey::Kind::Number);
  return k.required ? getDouble(key, k.bounds) : getDouble(key, k.bounds, k.defaultNumber);
}

std::optional<double> ConfigNode::optionalNumber(const std::string& key) const {
  const CaseKey& k = schemaKey(key, CaseKey::Kind::Number);
  if (!has(key)) return std::nullopt;
  return getDouble(key, k.bounds);
}

std::int64_t ConfigNode::integer(const std::string& key) const {
  const CaseKey& k = schemaKey(key, CaseKey::Kind::Integer);
  return k.required ? getInt(key, k.minInt, k.maxInt)
                    : getInt(key, k.minInt, k.maxInt, k.defaultInt);
}

bool ConfigNode::boolean(const std::string& key) const {
  const CaseKey& k = schemaKey(key, CaseKey::Kind::Bool);
  return k.required ? getBool(key) : getBool(key, k.defaultBool);
}

std::string ConfigNode::text(const std::string& key) const {
  const CaseKey& k = schemaKey(key, CaseKey::Kind::String);
  return k.required ? getString(key) : getString(key, k.defaultString);
}

std::string ConfigNode::choice(const std::string& key) const {
  const CaseKey& k = schemaKey(key, CaseKey::Kind::Enum);
  return k.required ? getEnum(key, k.allowed) : getEnum(key, k.allowed, k.defaultString);
}

std::optional<ConfigNode> ConfigNode::section(const std::string& key) const {
  const CaseKey& k = schemaKey(key, CaseKey::Kind::Section);
  if (k.required) return child(key);
  return optionalChild(key);
}

std::vector<ConfigNode> ConfigNode::list(const std::string& key) const {
  const CaseKey& k = schemaKey(key, CaseKey::Kind::List);
  return childList(key, static_cast<std::size_t>(k.minInt), static_cast<std::size_t>(k.maxInt));
}

void ConfigNode::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (read_->count(key) == 0) {
      failAt(it->first, keyPath(key),
             "unknown key " + quoted(key) + "; allowed here: " + joinKeys(*read_));
    }
  }
}

}  // namespace railcosim::config
