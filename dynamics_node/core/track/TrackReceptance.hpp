#pragma once

#include <complex>

#include "dynamics_node/core/track/SlabTrackParams.hpp"

namespace railcosim::dynamics::track {

/// Point receptances [m/N] of the continuously supported slab track at angular frequency ω: the
/// fasteners smeared along the rail (stiffness and damping divided by the spacing), Euler–Bernoulli
/// rail and slab beams, infinite length. Vertical: rail on pads on the slab beam on its support
/// (two layers); lateral: rail on the lateral pad stiffness, slab laterally fixed. Computed as the
/// wavenumber integral α(ω) = (1/π) ∫₀^∞ dκ / D(κ, ω) of the beams' dynamic stiffness D
/// (docs/track.md §8). The discrete support (pinned–pinned resonance near 1 kHz) is not in this
/// model; the tests compare it with a discrete-support finite-element model.
class TrackReceptance {
 public:
  static std::complex<double> vertical(const SlabTrackParams& p, double omega_rad_s);
  static std::complex<double> lateral(const SlabTrackParams& p, double omega_rad_s);
};

}  // namespace railcosim::dynamics::track
