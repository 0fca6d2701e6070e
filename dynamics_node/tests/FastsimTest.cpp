// FASTSIM (Kalker 1982) against Kalker's linear theory (small creepage) and Coulomb
// saturation (large creepage); Shen–Hedrick–Elkins (1983) likewise.
#include "dynamics_node/core/contact/Fastsim.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dynamics_node/core/contact/LinearCreep.hpp"
#include "dynamics_node/core/contact/ShenHedrickElkins.hpp"

namespace railcosim::dynamics::contact {

namespace {
CreepInput baseInput() {
  CreepInput in;
  in.a_m = 6e-3;
  in.b_m = 4e-3;
  in.normalLoad_N = 6e4;
  in.friction = 0.3;
  in.shearModulus_Pa = 82e9;
  in.poisson = 0.28;
  return in;
}
}  // namespace

// For creepages far below saturation FASTSIM's Fx and Fy equal the linear theory (its
// flexibilities are chosen that way) and the error falls as the grid is refined.
TEST(FastsimTest, ConvergesToLinearTheoryForSmallCreepage) {
  CreepInput in = baseInput();
  in.xi = 1e-6;
  in.eta = 2e-6;
  in.phi_1pm = 1e-4;
  const auto lin = LinearCreep::forces(in);
  const auto coarse = Fastsim(10, 10).forces(in);
  const auto fine = Fastsim(80, 80).forces(in);
  EXPECT_NEAR(fine.fx_N / lin.fx_N, 1.0, 0.01);
  EXPECT_NEAR(fine.fy_N / lin.fy_N, 1.0, 0.01);
  EXPECT_LT(std::fabs(fine.fx_N / lin.fx_N - 1), std::fabs(coarse.fx_N / lin.fx_N - 1) + 1e-12);
  EXPECT_LT(fine.fx_N, 0.0);  // force on the wheel opposes its slip
  EXPECT_LT(fine.fy_N, 0.0);
  // Spin alone: Fy = −G (ab)^1.5 C23 φ.
  in.xi = in.eta = 0.0;
  const auto spinLin = LinearCreep::forces(in);
  EXPECT_NEAR(Fastsim(80, 80).forces(in).fy_N / spinLin.fy_N, 1.0, 0.02);
}

// Large creepage: full sliding, the resultant approaches μN and points against the creepage.
// (With L1 ≠ L2 FASTSIM's sliding direction leans towards (ξ/L1, η/L2) — a known property of
// the simplified theory — so the direction is checked to 0.05 rad.)
TEST(FastsimTest, SaturatesAtCoulombLimitForLargeCreepage) {
  CreepInput in = baseInput();
  in.xi = 0.03;
  in.eta = -0.04;
  const auto f = Fastsim(40, 40).forces(in);
  const double mun = in.friction * in.normalLoad_N;
  EXPECT_NEAR(std::hypot(f.fx_N, f.fy_N) / mun, 1.0, 0.005);
  EXPECT_NEAR(std::atan2(f.fy_N, f.fx_N), std::atan2(-in.eta, -in.xi), 0.05);
  in.xi = 1.0, in.eta = 0.0;
  EXPECT_NEAR(-Fastsim(40, 40).forces(in).fx_N / mun, 1.0, 1e-3);
}

TEST(ShenHedrickElkinsTest, LinearForSmallAndSaturatedForLargeCreepage) {
  CreepInput in = baseInput();
  in.xi = 1e-7;
  in.eta = 1e-7;
  const auto lin = LinearCreep::forces(in);
  const auto she = ShenHedrickElkins::forces(in);
  EXPECT_NEAR(she.fx_N / lin.fx_N, 1.0, 1e-3);
  EXPECT_NEAR(she.fy_N / lin.fy_N, 1.0, 1e-3);
  in.xi = 0.05;
  in.eta = 0.02;
  const auto big = ShenHedrickElkins::forces(in);
  EXPECT_NEAR(std::hypot(big.fx_N, big.fy_N), in.friction * in.normalLoad_N, 1e-6);
  // The reduction factor is continuous at u = 3 and never lets the force exceed μN.
  EXPECT_NEAR(ShenHedrickElkins::reduction(3.0 - 1e-12), ShenHedrickElkins::reduction(3.0 + 1e-12),
              1e-9);
  for (double u = 0.01; u < 10.0; u += 0.01) {
    EXPECT_LE(u * ShenHedrickElkins::reduction(u), 1.0 + 1e-12) << u;
  }
}

}  // namespace railcosim::dynamics::contact
