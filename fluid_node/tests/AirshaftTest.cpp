// Airshaft (side branch to the open air) in the tunnel flow solver, against the linear
// acoustics of a side branch that is a uniform duct open at its far end (plane waves in the
// branch, reflection −1 at the open top after the return time T = 2L_eff/c; Kinsler, Frey,
// Coppens & Sanders, Fundamentals of Acoustics, 4th ed., §10.2 and §10.8–10.9):
//  - a pressure step p_i passing the junction of two equal ducts of area A_t: the volume-flux
//    balance 2A_t(p_i − p_j) = A_s(f − g) with f + g = p_j, g(t) = −f(t − T) gives a transmitted
//    staircase p_j,n = (2A_t p_i + 2A_s g_n)/(2A_t + A_s), g_n = −(p_j,n−1 − g_n−1), which tends to
//    the lumped-inertia decay p_i·exp(−t/τ), τ = 2A_t L_eff/(A_s c);
//  - a closed duct of volume V with one shaft resonates where the duct's compliance balances
//    the branch's impedance i(ρc/A_s)tan(kL_eff): kL_eff·tan(kL_eff) = A_s L_eff/V (the lumped
//    Helmholtz resonator (kL_eff)² = A_s L_eff/V is 3.5 % higher here).
// Losses and shaft friction are off in both (linear, loss-free theory).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fluid_node/core/TunnelFlowSolver.hpp"

namespace railcosim::fluid::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

AirshaftSpec lossFreeShaft(double x) {
  AirshaftSpec a;
  a.x_m = x;
  a.area_m2 = 5.94;  // Stanton's 9-ft brick shafts (Fox & Higton 1979, Fig. 3)
  a.perimeter_m = 8.64;
  a.length_m = 25.0;
  a.roughness_m = 0.0;
  a.loss_out = a.loss_in = 0.0;
  a.end_correction_factor = 1.64;
  return a;
}

double effectiveLength(const AirshaftSpec& a) {
  return a.length_m + a.end_correction_factor * std::sqrt(a.area_m2 / kPi);
}

TEST(AirshaftTest, TransmittedStepDecaysWithTheJunctionTimeConstant) {
  FlowSolverSettings s;
  s.length_m = 1600.0;
  s.cell_size_m = 0.5;
  s.duct_area_m2 = 36.98;
  s.duct_perimeter_m = 21.56;
  s.left = s.right = BoundaryKind::Transmissive;
  const double xShaft = 800.0;
  s.airshafts = {lossFreeShaft(xShaft)};
  TunnelFlowSolver solver(s);
  const Atmosphere& atm = s.atmosphere;
  const double c = atm.soundSpeed();
  const double rho = atm.density();
  const double dp = 50.0;  // small: linear acoustics
  const double stepX = 700.0;
  std::vector<Primitive> cells(solver.cellCount());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double p = solver.cellCentre_m(i) < stepX ? dp : 0.0;  // right-running simple wave
    cells[i] = {rho + p / (c * c), p / (rho * c), atm.pressure_pa + p};
  }
  solver.setPrimitives(cells);
  const double probe = 850.0;
  const double tau =
      2.0 * s.duct_area_m2 * effectiveLength(s.airshafts[0]) / (s.airshafts[0].area_m2 * c);
  EXPECT_NEAR(tau, solver.airshafts()[0].relaxationTime_s(s.duct_area_m2), 1e-12);
  const double tJunction = (xShaft - stepX) / c;  // step reaches the shaft
  const double tProbe = (probe - stepX) / c;      // ... and the probe
  const double T = 2.0 * effectiveLength(s.airshafts[0]) / c;
  const double at = s.duct_area_m2;
  const double as = s.airshafts[0].area_m2;
  // Staircase of the exact linear solution, sampled mid-stair (away from the fronts).
  double g = 0.0;
  double pj = 0.0;
  for (int n = 0; n * T < 1.6; ++n) {
    if (n > 0) g = -(pj - g);
    pj = (2.0 * at * dp + 2.0 * as * g) / (2.0 * at + as);
    const double t = (n + 0.5) * T;
    solver.advanceTo(tProbe + t);
    // 1 % of the step: the junction is spread over the shaft's diameter (2.75 m = 8 ms), the
    // step over ~3 cells.
    EXPECT_NEAR(solver.gaugePressureAt(probe), pj, 0.01 * dp) << "t = " << t;
    // ... and the staircase follows the lumped-inertia decay within a stair's height.
    EXPECT_NEAR(pj, dp * std::exp(-t / tau), 0.1 * dp) << "t = " << t;
  }
  // The shaft flow approaches the loss-free limit Q_s = 2p_i A_t/(ρc) (lumped: 1 − e^(−t/τ)).
  const double q = solver.shaftMassFlow_kg_s(0) / rho;
  const double t = solver.time_s() - tJunction;
  const double qMax = 2.0 * dp * s.duct_area_m2 / (rho * c);
  EXPECT_NEAR(q, qMax * (1.0 - std::exp(-t / tau)), 0.05 * qMax);
}

TEST(AirshaftTest, ClosedDuctWithShaftRingsAtTheHelmholtzFrequency) {
  FlowSolverSettings s;
  s.length_m = 20.0;
  s.cell_size_m = 0.5;
  s.duct_area_m2 = 36.98;
  s.duct_perimeter_m = 21.56;
  s.left = s.right = BoundaryKind::Wall;
  s.airshafts = {lossFreeShaft(10.0)};
  TunnelFlowSolver solver(s);
  const Atmosphere& atm = s.atmosphere;
  const double c = atm.soundSpeed();
  const double dp = 100.0;
  solver.setPrimitives(std::vector<Primitive>(
      solver.cellCount(), Primitive{atm.density() * std::pow(1.0 + dp / atm.pressure_pa, 1.0 / 1.4),
                                    0.0, atm.pressure_pa + dp}));
  // kL tan(kL) = A_s L / V by bisection on (0, π/2).
  const double l = effectiveLength(s.airshafts[0]);
  const double rhs = s.airshafts[0].area_m2 * l / (s.duct_area_m2 * s.length_m);
  double lo = 0.0, hi = 1.5;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid * std::tan(mid) < rhs ? lo : hi) = mid;
  }
  const double omega = 0.5 * (lo + hi) * c / l;
  // Downward zero crossings of the duct pressure: p = dp·cos(ωt) crosses at (2k + 1/2)π/ω... use
  // all crossings, spaced by half a period.
  std::vector<double> crossings;
  double tPrev = 0.0;
  double pPrev = dp;
  const double dt = 1e-3;
  for (int n = 1; n * dt <= 4.0; ++n) {
    solver.advanceTo(n * dt);
    const double p = solver.gaugePressureAt(10.0);
    if ((p < 0.0) != (pPrev < 0.0)) crossings.push_back(tPrev + dt * pPrev / (pPrev - p));
    tPrev = n * dt;
    pPrev = p;
  }
  ASSERT_GE(crossings.size(), 4u);
  const double halfPeriod =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // The duct's own compliance is lumped: O((k·20 m)²) ≈ 0.5 %; 1.5 % for that, the spread
  // opening and the grid (the lumped Helmholtz value is 3.5 % off).
  EXPECT_NEAR(halfPeriod, kPi / omega, 0.015 * kPi / omega);
  EXPECT_NEAR(crossings.front(), 0.5 * kPi / omega, 0.015 * kPi / omega);
}

TEST(AirshaftTest, StillAirStaysStillWithAShaft) {
  FlowSolverSettings s;
  s.length_m = 200.0;
  s.cell_size_m = 1.0;
  s.airshafts = {lossFreeShaft(100.0)};
  s.airshafts[0].loss_out = s.airshafts[0].loss_in = 1.5;
  s.airshafts[0].roughness_m = 0.003;
  TunnelFlowSolver solver(s);
  solver.advanceTo(1.0);
  EXPECT_EQ(solver.state().shaft_velocity_m_s[0], 0.0);
  EXPECT_FALSE(solver.state().shaft_waves[0].time_s.empty());
  for (double f : solver.state().shaft_waves[0].up_pa) EXPECT_EQ(f, 0.0);
  for (double g : solver.state().shaft_waves[0].down_pa) EXPECT_EQ(g, 0.0);
  for (std::size_t i = 0; i < solver.cellCount(); ++i)
    ASSERT_LT(std::fabs(solver.primitive(i).p - s.atmosphere.pressure_pa), 1e-9);
}

// The shaft's wave record is part of the state: a redo from a checkpoint is bit-identical (the
// coupler's sub-iterations, docs/fluid.md "Call sequence").
TEST(AirshaftTest, RedoFromCheckpointIsBitIdentical) {
  FlowSolverSettings s;
  s.length_m = 400.0;
  s.cell_size_m = 1.0;
  s.duct_area_m2 = 36.98;
  s.duct_perimeter_m = 21.56;
  s.airshafts = {lossFreeShaft(150.0), lossFreeShaft(250.0)};
  s.airshafts[1].loss_out = s.airshafts[1].loss_in = 1.5;
  TrainSpec train;
  train.speed_m_s = 35.3;
  train.nose_start_x_m = -5.0;
  train.area_m2 = 8.2;
  train.perimeter_m = 10.0;
  train.nose_length_m = 2.0;
  train.tail_length_m = 1.0;
  train.cars = {CarSpec{"loco", 20.0}};
  s.train = train;
  TunnelFlowSolver solver(s);
  solver.advanceTo(1.0);
  const TunnelFlowSolver::State checkpoint = solver.state();
  solver.advanceTo(1.5);
  const TunnelFlowSolver::State first = solver.state();
  solver.setState(checkpoint);
  solver.advanceTo(1.5);
  const TunnelFlowSolver::State redo = solver.state();
  EXPECT_EQ(first.mass, redo.mass);
  EXPECT_EQ(first.energy, redo.energy);
  EXPECT_EQ(first.shaft_velocity_m_s, redo.shaft_velocity_m_s);
  EXPECT_EQ(first.shaft_waves[1].up_pa, redo.shaft_waves[1].up_pa);
  EXPECT_EQ(first.shaft_waves[1].down_pa, redo.shaft_waves[1].down_pa);
  EXPECT_NE(first.shaft_velocity_m_s[0], 0.0);  // the shafts were working
}

}  // namespace
}  // namespace railcosim::fluid::core
