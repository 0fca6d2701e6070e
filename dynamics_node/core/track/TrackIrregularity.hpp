#pragma once

#include "dynamics_node/core/track/IrregularitySample.hpp"

namespace railcosim::dynamics::track {

/// Irregularity of both rails at one position x, track frame (x along, y left, z up) [m], and
/// their slopes d/dx [-]. Multiply a slope by the speed to get the rate seen by a wheel.
struct RailIrregularity {
  double zLeft_m = 0.0, zRight_m = 0.0;  ///< rail vertical displacement, + up
  double yLeft_m = 0.0, yRight_m = 0.0;  ///< rail lateral displacement, + left
  double dzLeft = 0.0, dzRight = 0.0, dyLeft = 0.0, dyRight = 0.0;
};

/// Evaluates a sampled irregularity at any x for the time integration (docs/track.md §4).
///
/// Rails from the components: z_left = v + c/2, z_right = v − c/2 (c = cross-level
/// z_left − z_right), y_left = a + g/2, y_right = a − g/2 (g = gauge widening: the left rail
/// moves left, the right rail right). Between samples: cubic Hermite with the sample slopes
/// (exact spectral slopes for generated samples), so values and slopes are continuous.
/// A periodic sample wraps around; a measured one holds its end values outside its range
/// (check covers()). No allocation in at().
class TrackIrregularity {
 public:
  explicit TrackIrregularity(IrregularitySample sample);

  RailIrregularity at(double x_m) const;
  bool covers(double x_m) const;
  const IrregularitySample& sample() const { return s_; }
  /// Component value and slope at x (Hermite), for tests and tools.
  double component(Component c, double x_m, double* slope = nullptr) const;

 private:
  IrregularitySample s_;
  double length_m_ = 0.0;
};

}  // namespace railcosim::dynamics::track
