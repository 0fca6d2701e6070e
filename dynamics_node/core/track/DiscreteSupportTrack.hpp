#pragma once

#include <complex>

#include "dynamics_node/core/track/SlabTrackParams.hpp"

namespace railcosim::dynamics::track {

/// Finite-element reference model of the slab track under one rail (docs/track.md §8): an
/// Euler–Bernoulli rail beam on discrete fasteners (spring–dampers at the fastener spacing) over
/// an Euler–Bernoulli slab beam on a continuous support (consistent Winkler matrices); lateral: the
/// rail beam on discrete lateral fasteners to a fixed slab. Cubic Hermite elements, 4 per
/// fastener bay, bays on each side of the load, free ends (the response has decayed there).
/// Point receptances [m/N] solved directly from (K + iωC − ω²M) u = F (sparse LU).
class DiscreteSupportTrack {
 public:
  enum class LoadPoint { MidSpan, OverFastener };

  explicit DiscreteSupportTrack(const SlabTrackParams& p, int baysEachSide = 60);

  std::complex<double> vertical(double omega_rad_s, LoadPoint at) const;
  std::complex<double> lateral(double omega_rad_s, LoadPoint at) const;

 private:
  std::complex<double> solve(double omega_rad_s, LoadPoint at, bool vertical) const;
  SlabTrackParams p_;
  int bays_;
};

}  // namespace railcosim::dynamics::track
