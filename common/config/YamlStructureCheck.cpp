#include "common/config/YamlStructureCheck.hpp"

#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "common/config/ConfigError.hpp"
#include "common/config/InputLimits.hpp"

namespace railcosim::config {
namespace {

std::string position(const std::string& source, const YAML::Mark& m) {
  std::ostringstream os;
  os << source;
  if (m.line >= 0) os << ':' << (m.line + 1) << ':' << (m.column + 1);
  return os.str();
}

class Checker : public YAML::EventHandler {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}

  int documents() const { return documents_; }

  void OnDocumentStart(const YAML::Mark& m) override {
    if (++documents_ > 1) {
      fail(m, "a second YAML document ('---'); allowed: one document per case file");
    }
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override { node(m, anchor, ""); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override {
    fail(m,
         "YAML alias ('*name'); aliases and anchors are not allowed in a case: write the "
         "value out where it is used");
  }
  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                const std::string&) override {
    node(m, anchor, tag);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(m, anchor, tag);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(m, anchor, tag);
    maps_.back() = true;
  }
  void OnMapEnd() override { close(); }

 private:
  [[noreturn]] void fail(const YAML::Mark& m, const std::string& what) const {
    throw ConfigError(position(source_, m) + ": " + what);
  }
  void node(const YAML::Mark& m, YAML::anchor_t anchor, const std::string& tag) {
    if (anchor != YAML::NullAnchor) {
      fail(m,
           "YAML anchor ('&name'); aliases and anchors are not allowed in a case: write the "
           "value out where it is used");
    }
    // yaml-cpp reports "?" for untagged plain nodes and "!" for quoted scalars.
    if (!tag.empty() && tag != "?" && tag != "!") {
      fail(m, "YAML tag " + quoted(tag) +
                  " is not allowed; a case holds plain values, lists and mappings");
    }
    // Entries of the enclosing mapping (a key and its value are two children).
    if (!maps_.empty() && maps_.back() && ++children_.back() > 2 * InputLimits::kMaxMappingKeys) {
      fail(m, "more than " + std::to_string(InputLimits::kMaxMappingKeys) + " keys in one mapping");
    }
    if (++nodes_ > InputLimits::kMaxYamlNodes) {
      fail(m, "more than " + std::to_string(InputLimits::kMaxYamlNodes) +
                  " values in one document; a case needs far fewer");
    }
  }
  void open(const YAML::Mark& m, YAML::anchor_t anchor, const std::string& tag) {
    node(m, anchor, tag);
    if (++depth_ > InputLimits::kMaxNesting) {
      fail(m, "lists and mappings nested deeper than " + std::to_string(InputLimits::kMaxNesting) +
                  " levels");
    }
    children_.push_back(0);
    maps_.push_back(false);
  }
  void close() {
    --depth_;
    children_.pop_back();
    maps_.pop_back();
  }

  std::string source_;
  int documents_ = 0;
  int depth_ = 0;
  std::size_t nodes_ = 0;
  std::vector<std::size_t> children_;  // per open container
  std::vector<bool> maps_;             // per open container: a mapping?
};

}  // namespace

void YamlStructureCheck::run(const std::string& text, const std::string& sourceName) {
  if (text.size() > InputLimits::kMaxCaseBytes) {
    throw ConfigError(sourceName + ": " + std::to_string(text.size()) +
                      " bytes of case text; allowed: at most " +
                      std::to_string(InputLimits::kMaxCaseBytes));
  }
  if (text.find('\0') != std::string::npos) {
    throw ConfigError(sourceName + ": the case text holds a NUL byte; allowed: YAML text");
  }
  std::istringstream in(text);
  Checker checker(sourceName);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(checker)) {
    }
  } catch (const ConfigError&) {
    throw;
  } catch (const YAML::ParserException& e) {
    throw ConfigError(position(sourceName, e.mark) + ": not valid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(sourceName + ": not valid YAML: " + e.msg);
  }
}

}  // namespace railcosim::config
