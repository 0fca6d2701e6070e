#include "common/config/CaseDocument.hpp"

#include "common/config/BoundedFile.hpp"
#include "common/config/Excerpt.hpp"
#include "common/config/InputLimits.hpp"
#include "common/config/YamlStructureCheck.hpp"

#include <filesystem>
#include <set>
#include <sstream>
#include <vector>

namespace railcosim::config {
namespace {

std::string position(const std::string& source, const YAML::Mark& m) {
  std::ostringstream os;
  os << source << ':' << (m.line + 1) << ':' << (m.column + 1);
  return os.str();
}

void rejectDuplicates(const YAML::Node& n, const std::string& path, const std::string& source) {
  if (n.IsMap()) {
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar().empty()) {
        throw ConfigError(position(source, it->first.Mark()) + ": " +
                          (path.empty() ? std::string("(top level)") : path) +
                          ": a key must be a plain, non-empty name");
      }
      const std::string key = it->first.Scalar();
      const std::string p = path.empty() ? key : path + "." + key;
      if (!seen.insert(key).second) {
        throw ConfigError(position(source, it->first.Mark()) + ": " + p + ": duplicate key " +
                          quoted(key) + " (each key may appear once)");
      }
      rejectDuplicates(it->second, p, source);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      rejectDuplicates(n[i], path + "[" + std::to_string(i) + "]", source);
    }
  }
}

}  // namespace

CaseDocument::CaseDocument(std::string text, std::string source, YAML::Node root)
    : text_(std::move(text)), source_(std::move(source)), root_(std::move(root)) {}

namespace {

std::string readCaseFile(const std::string& path, const std::string& what = "case file") {
  return BoundedFile::read(path, InputLimits::kMaxCaseBytes, what);
}

// Deep merge: mappings merge key by key, anything else in `over` replaces `base`. Depth is
// bounded by YamlStructureCheck (every input passed it).
YAML::Node merge(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (auto it = over.begin(); it != over.end(); ++it) {
    const std::string key = it->first.Scalar();
    const YAML::Node existing = out[key];
    out[key] = existing.IsDefined() ? merge(existing, it->second) : YAML::Clone(it->second);
  }
  return out;
}

/// Resolves `extends:` chains with caps on depth and on the number of files.
class ExtendsResolver {
 public:
  YAML::Node load(const std::filesystem::path& file, const std::string& text) {
    const std::string key = std::filesystem::weakly_canonical(file).string();
    for (const auto& c : chain_) {
      if (c == key) throw ConfigError(file.string() + ": extends: circular chain of case files");
    }
    if (chain_.size() >= InputLimits::kMaxExtendsDepth) {
      throw ConfigError(file.string() + ": extends: chain deeper than " +
                        std::to_string(InputLimits::kMaxExtendsDepth) + " files");
    }
    chain_.push_back(key);
    const CaseDocument own = CaseDocument::fromText(text, file.string());
    YAML::Node root = YAML::Load(own.text());
    const YAML::Node ext = root["extends"];
    if (!ext.IsDefined()) {
      chain_.pop_back();
      return root;
    }
    std::vector<std::string> bases;
    if (ext.IsScalar()) {
      bases.push_back(ext.Scalar());
    } else if (ext.IsSequence()) {
      for (const auto& b : ext) {
        if (!b.IsScalar() || b.Scalar().empty()) break;
        bases.push_back(b.Scalar());
      }
    }
    if (bases.empty() || (ext.IsSequence() && bases.size() != ext.size())) {
      throw ConfigError(position(file.string(), ext.Mark()) +
                        ": extends: expected a case file name or a list of them");
    }
    if (files_ + bases.size() > InputLimits::kMaxExtendsFiles) {
      throw ConfigError(position(file.string(), ext.Mark()) +
                        ": extends: " + std::to_string(files_ + bases.size()) +
                        " base files in the chain; allowed: at most " +
                        std::to_string(InputLimits::kMaxExtendsFiles));
    }
    files_ += bases.size();
    YAML::Node merged(YAML::NodeType::Map);
    for (const auto& b : bases) {
      const std::filesystem::path basePath = file.parent_path() / b;
      std::error_code ec;
      if (!std::filesystem::exists(basePath, ec)) {
        throw ConfigError(position(file.string(), ext.Mark()) + ": extends: " + quoted(b) +
                          " not found next to " + file.filename().string());
      }
      std::string baseText;
      try {
        baseText = readCaseFile(basePath.string());
      } catch (const ConfigError& e) {
        throw ConfigError(position(file.string(), ext.Mark()) + ": extends: " + e.what());
      }
      merged = merge(merged, load(basePath, baseText));
    }
    root.remove("extends");
    chain_.pop_back();
    return merge(merged, root);
  }

 private:
  std::vector<std::string> chain_;
  std::size_t files_ = 0;
};

}  // namespace

CaseDocument CaseDocument::fromFile(const std::string& path, const std::string& what) {
  const std::string text = readCaseFile(path, what);
  const CaseDocument own = fromText(text, path);
  if (!own.root_["extends"].IsDefined()) return own;
  ExtendsResolver resolver;
  const YAML::Node merged = resolver.load(path, text);
  YAML::Emitter out;
  out << merged;
  return fromText(std::string(out.c_str()) + "\n", path + " (merged with its base)");
}

CaseDocument CaseDocument::fromText(const std::string& text, const std::string& sourceName) {
  YamlStructureCheck::run(text, sourceName);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(position(sourceName, e.mark) + ": not valid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(sourceName + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) {
    throw ConfigError(sourceName +
                      ": the case must be a YAML mapping of sections (run, coupling, train, ...), "
                      "got " +
                      std::string(root.IsSequence() ? "a list"
                                  : root.IsScalar() ? "plain text"
                                                    : "an empty document"));
  }
  rejectDuplicates(root, "", sourceName);
  return CaseDocument(text, sourceName, root);
}

ConfigNode CaseDocument::root() const {
  return ConfigNode(root_, "", source_);
}

}  // namespace railcosim::config
