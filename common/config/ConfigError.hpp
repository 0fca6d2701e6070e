#pragma once

#include <stdexcept>
#include <string>

#include "common/config/Excerpt.hpp"

namespace railcosim::config {

/// A user error in a case file or a command line: the message names the file, line, YAML path,
/// the offending value and what is allowed. It is always one line of bounded length (control
/// characters escaped, cut at InputLimits::kMaxMessageChars), whatever the input held.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(oneLine(message)) {}
};

}  // namespace railcosim::config
