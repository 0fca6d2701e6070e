#pragma once

#include <complex>

#include "dynamics_node/core/track/SlabTrackParams.hpp"

namespace railcosim::dynamics::track {

/// The track under one wheel as a few lumped masses moving with the wheelset (docs/track.md §8):
/// vertical: rail (modal mass) on the pad stiffness/damping on the slab (modal mass) on its
/// support; lateral: rail (modal mass) on the lateral pad stiffness/damping to the slab, which is
/// laterally fixed. Built by fit() so that its point receptance reproduces the continuously
/// supported track's (TrackReceptance) in 0–fitBand: the static stiffness exactly, the masses and
/// rail's modal mass and pad damping by a minimax fit (grid search) of magnitude and phase
/// (10° weighted as 10 %); the slab's modal mass and support damping from its own decay length.
/// Forces on the rail mass, displacements positive up (vertical) and to the left (lateral).
struct MovingTrackSection {
  double railMass_kg = 0.0;       ///< vertical modal mass of the rail
  double padStiffness_N_m = 0.0;  ///< rail → slab, vertical
  double padDamping_Ns_m = 0.0;
  double slabMass_kg = 0.0;
  double supportStiffness_N_m = 0.0;  ///< slab → ground
  double supportDamping_Ns_m = 0.0;
  double railLateralMass_kg = 0.0;  ///< lateral modal mass of the rail
  double padLateralStiffness_N_m = 0.0;
  double padLateralDamping_Ns_m = 0.0;
  /// Largest of the magnitude error |α_section/α_continuous| − 1 and the phase error (10° = 0.1)
  /// over the fit band.
  double fitErrorVertical = 0.0;
  double fitErrorLateral = 0.0;

  /// Equivalent section of the continuously supported track over 0–band_Hz.
  static MovingTrackSection fit(const SlabTrackParams& p, double band_Hz = 200.0);

  std::complex<double> verticalReceptance(double omega_rad_s) const;
  std::complex<double> lateralReceptance(double omega_rad_s) const;
};

}  // namespace railcosim::dynamics::track
