// Receptance of the moving track section against the slab-track models it stands for
// (docs/track.md §8; issue 12: within 10 % in 0–200 Hz).
#include <cmath>
#include <complex>
#include <cstdio>

#include <gtest/gtest.h>

#include "dynamics_node/core/track/DiscreteSupportTrack.hpp"
#include "dynamics_node/core/track/MovingTrackSection.hpp"
#include "dynamics_node/core/track/TrackReceptance.hpp"

namespace railcosim::dynamics::track {

namespace {
const double kPi = std::acos(-1.0);
}

// Static point compliance of an infinite Euler–Bernoulli beam on a Winkler foundation k':
// w/F = β/(2k'), β = (k'/4EI)^¼ (Timoshenko 1940s; e.g. Knothe & Grassie 1993, VSD 22, eq. 2).
TEST(TrackReceptance, WinklerBeamStaticComplianceIsTheClosedForm) {
  SlabTrackParams p;
  const double k = p.padLateralStiffness_N_m / p.fastenerSpacing_m;
  const double beta = std::pow(k / (4.0 * p.railBendingLateral_Nm2()), 0.25);
  const std::complex<double> a = TrackReceptance::lateral(p, 0.0);
  EXPECT_NEAR(a.real() / (beta / (2.0 * k)), 1.0, 1e-5);
  EXPECT_NEAR(a.imag(), 0.0, 1e-15);
  // Dynamic: (1 − m'ω²/k' + iωc'/k')^(−3/4) times the static value (same closed form, complex β).
  const double w = 2.0 * kPi * 150.0;
  const std::complex<double> s(1.0 - p.railMass_kg_m * w * w / k,
                               w * p.padLateralDamping_Ns_m / p.fastenerSpacing_m / k);
  const std::complex<double> closed = beta / (2.0 * k) * std::pow(s, -0.75);
  EXPECT_LT(std::abs(TrackReceptance::lateral(p, w) / closed - 1.0), 1e-5);
}

// The moving section (lumped rail, pad, slab, support) against the discrete-support FE model of
// the full track, load at mid-span and over a fastener: |α_section/α_FE − 1| ≤ 0.1 over
// 0–200 Hz in 2 Hz steps, vertical and lateral (issue 12 "What it must show"); phase within 10°.
TEST(MovingTrackSection, ReceptanceWithinTenPercentOfTheDiscreteSupportModel) {
  const SlabTrackParams p;
  const MovingTrackSection s = MovingTrackSection::fit(p);
  const DiscreteSupportTrack fe(p);
  double worstV = 0.0, worstL = 0.0, worstPhaseV = 0.0, worstPhaseL = 0.0;
  for (int f = 0; f <= 200; f += 2) {
    const double w = 2.0 * kPi * f;
    for (auto at : {DiscreteSupportTrack::LoadPoint::MidSpan,
                    DiscreteSupportTrack::LoadPoint::OverFastener}) {
      const std::complex<double> rv = s.verticalReceptance(w) / fe.vertical(w, at);
      const std::complex<double> rl = s.lateralReceptance(w) / fe.lateral(w, at);
      worstV = std::max(worstV, std::fabs(std::abs(rv) - 1.0));
      worstL = std::max(worstL, std::fabs(std::abs(rl) - 1.0));
      worstPhaseV = std::max(worstPhaseV, std::fabs(std::arg(rv)));
      worstPhaseL = std::max(worstPhaseL, std::fabs(std::arg(rl)));
    }
  }
  std::printf(
      "section vs FE, 0-200 Hz: |alpha| error vertical %.3f lateral %.3f; phase error "
      "vertical %.1f deg lateral %.1f deg; fit error vs continuous %.3f / %.3f\n",
      worstV, worstL, worstPhaseV * 180.0 / kPi, worstPhaseL * 180.0 / kPi, s.fitErrorVertical,
      s.fitErrorLateral);
  EXPECT_LE(worstV, 0.10);
  EXPECT_LE(worstL, 0.10);
  EXPECT_LE(worstPhaseV * 180.0 / kPi, 10.0);
  EXPECT_LE(worstPhaseL * 180.0 / kPi, 10.0);
}

// The FE model and the wavenumber integral describe the same track: static compliance within 5 %.
// Smeared and discrete pads differ by a few % when βa ~ 1 (lateral: β = 1.8 1/m, a = 0.65 m;
// measured 3.9 % at mid-span), by ~1 % vertically (βa = 0.9).
TEST(DiscreteSupportTrack, StaticComplianceMatchesTheContinuousModel) {
  const SlabTrackParams p;
  const DiscreteSupportTrack fe(p);
  for (auto at :
       {DiscreteSupportTrack::LoadPoint::MidSpan, DiscreteSupportTrack::LoadPoint::OverFastener}) {
    EXPECT_NEAR(fe.vertical(0.0, at).real() / TrackReceptance::vertical(p, 0.0).real(), 1.0, 0.05);
    EXPECT_NEAR(fe.lateral(0.0, at).real() / TrackReceptance::lateral(p, 0.0).real(), 1.0, 0.05);
  }
}

}  // namespace railcosim::dynamics::track
