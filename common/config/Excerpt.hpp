#pragma once

#include <cstddef>
#include <string>

#include "common/config/InputLimits.hpp"

namespace railcosim::config {

/// A user value as it may appear in an error message, in single quotes: control characters
/// (newlines, tabs, NUL) written as escapes, so a message stays one line, and at most `maxChars`
/// characters, with the full length said when it was cut ("'aaaa...' (200000 characters)").
std::string quoted(const std::string& value, std::size_t maxChars = InputLimits::kMaxEchoChars);

/// A whole message made safe for one line: control characters escaped, cut to `maxChars`.
std::string oneLine(const std::string& message,
                    std::size_t maxChars = InputLimits::kMaxMessageChars);

}  // namespace railcosim::config
