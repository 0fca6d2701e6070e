#pragma once

#include <optional>
#include <string>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"
#include "dynamics_node/core/vehicle/ButterworthLowPass.hpp"
#include "dynamics_node/core/vehicle/RideIndices.hpp"

namespace railcosim::dynamics::vehicle {

/// Streamed bogie-frame lateral stability check (GB/T 5599 convention, RideIndices): 10 Hz
/// second-order Butterworth low-pass (ButterworthLowPass; none where 10 Hz is at or above the
/// Nyquist frequency of the step), then the longest run of
/// successive half-wave peaks with |a| ≥ limit; unstable from 6 such peaks. O(1) memory, so a run
/// of any length can be judged; RideIndices::bogieLateralStability is this over a record.
class LateralStabilityMonitor {
 public:
  explicit LateralStabilityMonitor(double dt_s, double limit_m_s2 = 8.0);
  void add(double a_m_s2);
  RideIndices::Stability result() const { return s_; }
  /// Restart: the filter memory and the peak count (the coefficients follow from dt).
  void saveState(core::StateWriter& out, const std::string& name) const;
  void restoreState(core::StateReader& in, const std::string& name);

 private:
  double limit_;
  std::optional<ButterworthLowPass> filter_;
  bool started_ = false;
  double prevY_ = 0.0, peak_ = 0.0;
  int run_ = 0;
  RideIndices::Stability s_;
};

}  // namespace railcosim::dynamics::vehicle
