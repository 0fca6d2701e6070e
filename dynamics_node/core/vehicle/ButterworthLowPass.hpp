#pragma once

#include <array>
#include <string>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"

namespace railcosim::dynamics::vehicle {

/// Butterworth low-pass of order 2 or 4 for a signal sampled at a fixed interval, streamed:
/// second-order sections obtained by the bilinear transform with the cut-off pre-warped, so the
/// digital filter has exactly |H| = 1/sqrt(2) at the cut-off and the maximally flat pass band of
/// the analogue prototype (Oppenheim & Schafer, Discrete-Time Signal Processing, 3rd ed., §7.1;
/// section k of order n has 1/Q = 2 sin((2k + 1)π/(2n)), the pole pairs of the Butterworth
/// polynomial: √2 for n = 2; 0.765 and 1.848 for n = 4). Used for the 20 Hz wheel–rail force
/// filter of the EN 14363 assessment (order 4, SafetyAssessment, docs/contact.md §10) and the
/// 10 Hz bogie-frame filter of the stability check (order 2, LateralStabilityMonitor).
///
/// The first sample sets the filter's state to its steady state for that value, so a signal that
/// starts at a non-zero level (a static wheel load) has no start-up transient.
class ButterworthLowPass {
 public:
  /// cutoff_Hz must lie in (0, 0.5 / dt_s): below the Nyquist frequency (applies()); order 2 or 4.
  ButterworthLowPass(double cutoff_Hz, double dt_s, int order = 4);
  /// True if a cut-off at cutoff_Hz lies below the Nyquist frequency of the sampling dt_s (above
  /// it there is nothing for the filter to remove, and it cannot be built).
  static bool applies(double cutoff_Hz, double dt_s) {
    return dt_s > 0.0 && cutoff_Hz > 0.0 && cutoff_Hz * dt_s < 0.5;
  }
  /// Filters one sample and returns the filtered value.
  double add(double x);
  /// Restart: the sections' states, bit for bit.
  void saveState(core::StateWriter& out, const std::string& name) const;
  void restoreState(core::StateReader& in, const std::string& name);

 private:
  struct Section {
    double b0 = 0, b1 = 0, b2 = 0, a1 = 0, a2 = 0;  // normalised by a0
    double s1 = 0, s2 = 0;                          // transposed direct form II state
  };
  std::array<Section, 2> sections_{};
  std::size_t count_ = 0;  // sections in use: order / 2
  bool started_ = false;
};

}  // namespace railcosim::dynamics::vehicle
