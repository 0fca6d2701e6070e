#pragma once

#include <stdexcept>
#include <string>

namespace railcosim::coupler::core {

/// The run cannot go on (divergence, a lost or failing node, a timeout); ends it with ABORT.
class CouplingError : public std::runtime_error {
 public:
  explicit CouplingError(const std::string& what) : std::runtime_error(what) {}
};

/// A node rejected its section of the case while configuring: a user error (exit code 2).
class CaseRejected : public CouplingError {
 public:
  explicit CaseRejected(const std::string& what) : CouplingError(what) {}
};

}  // namespace railcosim::coupler::core
