#pragma once

// Compiled by wmake as well (C++11 there): plain standard types only.
#include <cstdint>
#include <string>
#include <vector>

namespace railcosim {
namespace openfoam {
namespace bridge {

/// What the OpenFOAM time loop is told to do next by the fluid-role protocol adapter.
struct BridgeCommand {
  /// Checkpoint: write the accepted state as a time folder (docs/restart.md) and answer with a
  /// TimeFolderCheckpoint; Prune: delete the checkpoint time folders of steps before `step`.
  enum class Kind { Advance, Finish, Abort, Checkpoint, Prune };
  Kind kind = Kind::Abort;
  /// Advance: the state already advanced in this step; restore the step start first.
  bool restoreFirst = false;
  std::uint32_t step = 0;       ///< physical step n (Checkpoint: accepted; Prune: oldest kept)
  std::uint32_t iteration = 0;  ///< sub-iteration k
  double t_s = 0.0;             ///< [s] t_n
  double dt_s = 0.0;            ///< [s]
  /// Applied kinematics, 18 per car in car order: pos, vel, acc (x y z roll pitch yaw each;
  /// track frame, displacement from the nominal path; m, rad and their rates).
  std::vector<double> kinematics;
  std::string reason;  ///< Abort: why
};

}  // namespace bridge
}  // namespace openfoam
}  // namespace railcosim
