#pragma once

#include <cstddef>
#include <vector>

#include <string>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"
#include "dynamics_node/core/vehicle/RideIndices.hpp"

namespace railcosim::dynamics::vehicle {

/// Streamed Sperling index: RideIndices::sperling over consecutive windows of window_s seconds
/// (the buffer holds one window, so memory does not grow with the run), result = the largest
/// window value. The last, incomplete window counts when it is the only one or at least half a
/// window long. A record shorter than one window gives exactly the whole-record value.
class SperlingWindows {
 public:
  SperlingWindows(double dt_s, double window_s, RideIndices::Direction direction);
  void add(double a_m_s2);
  double result() const;
  /// Restart: the open window's samples and the largest complete window.
  void saveState(core::StateWriter& out, const std::string& name) const;
  void restoreState(core::StateReader& in, const std::string& name);

 private:
  double dt_s_;
  std::size_t window_;
  RideIndices::Direction direction_;
  std::vector<double> buffer_;
  double maxComplete_ = 0.0;
  bool anyComplete_ = false;
};

}  // namespace railcosim::dynamics::vehicle
