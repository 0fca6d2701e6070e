#pragma once

#include <functional>
#include <string>

namespace railcosim::app {

/// Exit status of a user error in the case or on the command line (docs/protocol.md).
constexpr int kConfigErrorExit = 2;

/// The error handling the node mains share: runs body and returns its exit code; an exception
/// becomes one line "<program>: error: <what>" on stderr and the exit code kConfigErrorExit for
/// a config::ConfigError, otherErrorExit for any other std::exception.
int reportErrors(const std::string& program, const std::function<int()>& body,
                 int otherErrorExit = 1);

}  // namespace railcosim::app
