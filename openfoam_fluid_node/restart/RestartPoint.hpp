#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "common/dds/DdsSettings.hpp"

namespace railcosim::openfoam::restart {

/// Where the OpenFOAM run of a (re)started fluid node must start (docs/restart.md): the node
/// joins the run only to read the case (railcosim/case), and for a restart checks its state
/// file of the checkpoint the coupler chose (checksum as recorded) and the time folder it names
/// (digest over every rank's folder), before the solver reads a byte of it.
/// Call sequence: construct with the options, find().
class RestartPoint {
 public:
  struct Options {
    dds::DdsSettings dds;
    std::string nodeName;                      ///< the node's name (its state files' folder)
    std::filesystem::path checkpointDir;       ///< --checkpoint-dir of the node
    std::filesystem::path foamCase;            ///< the OpenFOAM case folder
    std::chrono::milliseconds timeout{60000};  ///< waiting for the case
  };

  struct Result {
    bool restart = false;    ///< the case is a restart
    std::string timeName;    ///< the time folder to start from (restart, no error)
    std::uint32_t step = 0;  ///< the checkpoint's step (restart)
    std::string error;       ///< why the run cannot start from it (one line; empty: it can)
    double check_s = 0.0;    ///< [s] reading and checking the state file and the time folder
  };

  explicit RestartPoint(Options options) : options_(std::move(options)) {}

  /// Waits for the case; throws std::runtime_error when none arrives within the timeout.
  Result find() const;

 private:
  Options options_;
};

}  // namespace railcosim::openfoam::restart
