#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"
#include "dynamics_node/core/vehicle/ButterworthLowPass.hpp"
#include "dynamics_node/core/vehicle/SlidingMean.hpp"

namespace railcosim::dynamics::vehicle {

/// The running-safety quantities of one car as a track test evaluates them (EN 14363:2016 §7.5,
/// the assessment quantities of the normal measuring method; table of filters and methods also
/// in the UIC 518 / EN 14363 course notes of GENSYS, "Acceptance test according to UIC 518"):
/// - the wheel–rail forces low-pass filtered at 20 Hz (4th-order Butterworth, ButterworthLowPass);
/// - the derailment quotient (Y/Q)_2m: sliding mean over 2 m of track of the filtered Y/Q of each
///   wheel, largest |value|;
/// - the track-shift force (ΣY)_2m: sliding mean over 2 m of the wheelset's filtered Y_left +
///   Y_right, largest |value|;
/// - the wheel unloading ΔQ/Q0 = (Q0 − Q)/Q0 and the smallest wheel load from the filtered Q.
/// Where the standard takes the 99.85 % percentile of a track section, this takes the maximum of
/// the whole run (at every sample, finer than the standard's 0.5 m step): never below the
/// standard's value. Streamed, memory fixed at construction. docs/contact.md §10.
class SafetyAssessment {
 public:
  static constexpr double kCutoff_Hz = 20.0;  ///< EN 14363 force filter
  static constexpr double kWindow_m = 2.0;    ///< EN 14363 sliding-mean length

  struct Result {
    double derailmentQuotient2m = 0.0;      ///< max |(Y/Q)_2m| over the 8 wheels
    double wheelsetLateralForce2m_N = 0.0;  ///< max |(ΣY)_2m| over the 4 wheelsets [N]
    double unloadingRatio = 0.0;            ///< max (Q0 − Q_20Hz)/Q0 over the 8 wheels
    double minWheelLoad_N = 0.0;            ///< min Q_20Hz over the 8 wheels [N]
  };

  /// dt_s: sample interval; speed_mps: running speed (sets the 2 m window, at least 1 sample);
  /// staticWheelLoad_N: Q0 of the 8 wheels, wheelset-major (ws1 left, ws1 right, ws2 left, …).
  SafetyAssessment(double dt_s, double speed_mps, const std::array<double, 8>& staticWheelLoad_N);
  /// One sample: rail-on-wheel lateral (Y) and vertical (Q) forces of the 8 wheels [N].
  void add(const std::array<double, 8>& lateral_N, const std::array<double, 8>& vertical_N);
  Result result() const;
  /// A new running speed (the critical-speed run's falling speed): the 2 m windows get the
  /// length of the new speed and start empty; the maxima found so far stay.
  void setSpeed(double speed_mps);
  /// Samples in the 2 m window.
  std::size_t windowSamples() const { return ratio_.front().length(); }
  void saveState(core::StateWriter& out, const std::string& name) const;
  void restoreState(core::StateReader& in, const std::string& name);

 private:
  double filtered(std::size_t i, double x);

  double dt_s_;
  std::array<double, 8> static_N_;
  bool filter_;  // false where 20 Hz is at or above the Nyquist frequency (nothing to remove)
  std::vector<ButterworthLowPass> lowPass_;  // 8 lateral, then 8 vertical
  std::vector<SlidingMean> ratio_;           // 8 wheels
  std::vector<SlidingMean> sumY_;            // 4 wheelsets
  double maxRatio_ = 0.0, maxSumY_ = 0.0, maxUnloading_ = 0.0;
  double minLoad_;
  long samples_ = 0;
};

}  // namespace railcosim::dynamics::vehicle
