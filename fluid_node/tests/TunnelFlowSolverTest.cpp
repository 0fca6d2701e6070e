// Verification of the quasi-1D finite-volume scheme (design §5): exact Riemann solution (Toro ch.
// 4), smooth-flow order, well-balanced rest state, conservation in a closed tube.
#include "fluid_node/core/TunnelFlowSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "fluid_node/tests/ExactRiemannSolver.hpp"

namespace railcosim::fluid::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Unit-length duct of unit area for the classical test problems (non-dimensional units:
/// the solver has no built-in scales, γ = 1.4).
FlowSolverSettings unitDuct(std::size_t cells, BoundaryKind ends) {
  FlowSolverSettings s;
  s.length_m = 1.0;
  s.cell_size_m = 1.0 / static_cast<double>(cells);
  s.duct_area_m2 = 1.0;
  s.duct_perimeter_m = 4.0;
  s.left = s.right = ends;
  s.atmosphere.pressure_pa = 1.0;
  s.atmosphere.temperature_k = 1.0 / s.atmosphere.gas_constant_j_kgk;  // ρ = 1
  s.numerics.cfl = 0.8;
  return s;
}

double sodL1(std::size_t cells, Limiter limiter) {
  FlowSolverSettings s = unitDuct(cells, BoundaryKind::Transmissive);
  s.numerics.limiter = limiter;
  TunnelFlowSolver solver(s);
  const Primitive left{1.0, 0.0, 1.0};
  const Primitive right{0.125, 0.0, 0.1};
  std::vector<Primitive> init(solver.cellCount());
  for (std::size_t i = 0; i < init.size(); ++i)
    init[i] = solver.cellCentre_m(i) < 0.5 ? left : right;
  solver.setPrimitives(init);
  const double tEnd = 0.2;
  solver.advanceTo(tEnd);
  const test::ExactRiemannSolver exact(left, right, 1.4);
  double l1 = 0.0;
  for (std::size_t i = 0; i < solver.cellCount(); ++i) {
    const double x = solver.cellCentre_m(i);
    l1 += std::fabs(solver.primitive(i).rho - exact.sample((x - 0.5) / tEnd).rho) *
          solver.cellSize_m();
  }
  return l1;
}

// Sod (1978) shock tube against the exact Riemann solution: density L1 error per grid and the
// observed order. Discontinuities bound the order of any consistent scheme by 1 (≈ 2/3 for the
// contact under TVD limiting), so the check is monotone convergence with order ≥ 0.6.
TEST(TunnelFlowSolverTest, SodShockTubeConvergesToExactSolution) {
  const std::vector<std::size_t> grids{100, 200, 400, 800};
  std::vector<double> err;
  for (std::size_t n : grids) err.push_back(sodL1(n, Limiter::VanLeer));
  const test::ExactRiemannSolver exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  EXPECT_NEAR(exact.pStar(), 0.30313, 1e-5);  // Toro Table 4.3, test 1
  EXPECT_NEAR(exact.uStar(), 0.92745, 1e-5);
  for (std::size_t k = 0; k < grids.size(); ++k) {
    std::printf("Sod N=%4zu  L1(rho)=%.4e", grids[k], err[k]);
    if (k > 0) std::printf("  order=%.2f", std::log2(err[k - 1] / err[k]));
    std::printf("\n");
  }
  EXPECT_LT(err[0], 0.02);  // 100 cells
  for (std::size_t k = 1; k < grids.size(); ++k) {
    EXPECT_LT(err[k], err[k - 1]);
    EXPECT_GT(std::log2(err[k - 1] / err[k]), 0.6);
  }
  // Second-order reconstruction must beat a first-order scheme error by a clear margin: compare
  // with the most diffusive limiter at the same grid.
  EXPECT_LT(err[2], sodL1(400, Limiter::Minmod));
}

double smoothL1(std::size_t cells) {
  // Entropy wave ρ = 1 + 0.2 sin 2πx in uniform u = 1, p = 1, periodic: exact after one period.
  FlowSolverSettings s = unitDuct(cells, BoundaryKind::Periodic);
  s.numerics.limiter = Limiter::VanLeer;
  s.numerics.cfl = 0.5;
  TunnelFlowSolver solver(s);
  std::vector<Primitive> init(solver.cellCount());
  const double h = solver.cellSize_m();
  for (std::size_t i = 0; i < init.size(); ++i) {
    const double xl = static_cast<double>(i) * h;
    // Cell average of the sine so the initial data carry no O(h²) error.
    const double avg =
        1.0 + 0.2 * (std::cos(2 * kPi * xl) - std::cos(2 * kPi * (xl + h))) / (2 * kPi * h);
    init[i] = {avg, 1.0, 1.0};
  }
  solver.setPrimitives(init);
  solver.advanceTo(1.0);
  double l1 = 0.0;
  for (std::size_t i = 0; i < init.size(); ++i)
    l1 += std::fabs(solver.primitive(i).rho - init[i].rho) * h;
  return l1;
}

// Smooth flow: observed order of the density L1 error close to 2 (MUSCL + SSP-RK3).
TEST(TunnelFlowSolverTest, SmoothFlowIsSecondOrder) {
  const std::vector<std::size_t> grids{50, 100, 200, 400};
  std::vector<double> err;
  for (std::size_t n : grids) err.push_back(smoothL1(n));
  for (std::size_t k = 0; k < grids.size(); ++k) {
    std::printf("smooth N=%4zu  L1(rho)=%.4e", grids[k], err[k]);
    if (k > 0) std::printf("  order=%.2f", std::log2(err[k - 1] / err[k]));
    std::printf("\n");
  }
  EXPECT_GT(std::log2(err[2] / err[3]), 1.8);
  EXPECT_GT(std::log2(err[1] / err[2]), 1.7);
}

TrainSpec testTrain() {
  TrainSpec t;
  t.speed_m_s = 0.0;
  t.nose_start_x_m = 150.0;
  t.area_m2 = 11.2;
  t.perimeter_m = 12.0;
  t.nose_length_m = 7.0;
  t.tail_length_m = 7.0;
  t.nose_loss_coefficient = 0.05;
  t.tail_loss_coefficient = 0.1;
  t.skin_friction_coefficient = 0.003;
  t.cars = {{"head", 25.675}, {"middle", 24.775}, {"tail", 25.675}};
  return t;
}

// A train at rest in still air inside the tunnel, with portals, friction and losses on: the
// discrete area source balances the pressure flux exactly, so the air stays at rest to round-off
// (a non-balanced source would drive spurious flow of order Δp ~ p·ΔA/A at the nose and tail).
TEST(TunnelFlowSolverTest, TrainAtRestInStillAirStaysAtRest) {
  FlowSolverSettings s;
  s.length_m = 300.0;
  s.cell_size_m = 1.0;
  s.darcy_friction = 0.017;
  s.train = testTrain();
  TunnelFlowSolver solver(s);
  solver.advanceTo(2.0);
  double maxU = 0.0;
  double maxDp = 0.0;
  for (std::size_t i = 0; i < solver.cellCount(); ++i) {
    const Primitive w = solver.primitive(i);
    maxU = std::max(maxU, std::fabs(w.u));
    maxDp = std::max(maxDp, std::fabs(w.p - s.atmosphere.pressure_pa));
  }
  std::printf("rest state after 2 s: max|u| = %.3e m/s, max|p - p_atm| = %.3e Pa\n", maxU, maxDp);
  EXPECT_LT(maxU, 1e-9);
  EXPECT_LT(maxDp, 1e-6);
}

double closedTubeDrift(double trainSpeed_m_s, double* energyDrift) {
  FlowSolverSettings s;
  s.length_m = 200.0;
  s.cell_size_m = 1.0;
  s.left = s.right = BoundaryKind::Wall;
  TrainSpec t = testTrain();
  t.speed_m_s = trainSpeed_m_s;
  t.nose_start_x_m = 120.0;
  t.skin_friction_coefficient = 0.0;
  t.nose_loss_coefficient = t.tail_loss_coefficient = 0.0;
  s.train = t;
  TunnelFlowSolver solver(s);
  std::vector<Primitive> init(solver.cellCount());
  for (std::size_t i = 0; i < init.size(); ++i) {
    const double x = solver.cellCentre_m(i);
    const double bump = 3000.0 * std::exp(-std::pow((x - 160.0) / 8.0, 2));
    init[i] = {s.atmosphere.density() * (1.0 + bump / (1.4 * 101325.0)), 0.0, 101325.0 + bump};
  }
  init[10] = {2.0, 30.0, 150000.0};  // a discontinuity too
  solver.setPrimitives(init);
  const double m0 = solver.totalMass_kg();
  const double e0 = solver.totalEnergy_j();
  solver.advanceTo(1.5);  // several wall reflections
  *energyDrift = std::fabs(solver.totalEnergy_j() - e0) / e0;
  return std::fabs(solver.totalMass_kg() - m0) / m0;
}

// Closed tube (walls at both ends), no friction: mass is conserved to round-off also while the
// train moves (its area change only redistributes the air); with the train at rest nothing does
// work on the air and the total energy is conserved to round-off as well.
TEST(TunnelFlowSolverTest, ClosedTubeConservesMassAndEnergy) {
  double de = 0.0;
  const double dmRest = closedTubeDrift(0.0, &de);
  std::printf("closed tube, train at rest: relative mass change %.2e, energy change %.2e\n", dmRest,
              de);
  EXPECT_LT(dmRest, 1e-13);
  EXPECT_LT(de, 1e-13);
  double deMoving = 0.0;
  const double dmMoving = closedTubeDrift(50.0, &deMoving);
  std::printf(
      "closed tube, train at 50 m/s: relative mass change %.2e (energy +%.2e by the "
      "train's work)\n",
      dmMoving, deMoving);
  EXPECT_LT(dmMoving, 1e-13);
  EXPECT_GT(deMoving, 1e-6);  // the moving train compresses the air: it does work
}

}  // namespace
}  // namespace railcosim::fluid::core
