// The coupling scheme on the analytic added-mass problem, in process (no DDS): the partitioned
// solution must converge to the monolithic one of the same discretization (Newmark average
// acceleration, Newmark 1959) and to the closed-form solution with that scheme's order.
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/config/CaseDocument.hpp"
#include "common/config/CaseOverrides.hpp"
#include "coupler_node/config/CouplerConfigReader.hpp"
#include "coupler_node/core/CouplingError.hpp"
#include "coupler_node/core/CouplingScheme.hpp"
#include "examples/verification/AddedMassFluidModel.hpp"
#include "examples/verification/StructureModel.hpp"
#include "examples/verification/VerificationConfigReader.hpp"
#include "tests/support/AnalyticOscillator.hpp"
#include "tests/support/InProcessTransport.hpp"

namespace railcosim::coupler::core {
namespace {

struct CoupledRun {
  verification::VerificationSettings problem;
  CouplerSettings settings;
  std::vector<StepReport> steps;
  int fluidSolves = 0;     ///< fluid advances of the whole run
  int dynamicsSolves = 0;  ///< dynamics advances of the whole run
  double meanIterations() const {
    double s = 0;
    for (const auto& r : steps) s += r.iterations;
    return s / static_cast<double>(steps.size());
  }
};

CoupledRun runCase(const std::string& file, const std::vector<std::string>& overrides) {
  const auto base = railcosim::config::CaseDocument::fromFile(std::string(RAILCOSIM_SOURCE_DIR) +
                                                              "/cases/verification/" + file);
  const auto doc = railcosim::config::CaseDocument::fromText(
      railcosim::config::applyOverrides(base.text(), file, overrides), file);
  CoupledRun run;
  run.settings = config::readCouplerSettings(doc);
  run.problem = verification::readVerificationSettings(doc.text(), file);
  verification::AddedMassFluidModel fluid(run.problem);
  verification::StructureModel structure(run.problem);
  testing::InProcessTransport transport(fluid, structure);
  CouplingScheme scheme(run.settings, transport);
  scheme.initialize(structure.outputs(), fluid.outputs());
  for (unsigned n = 0; n < run.settings.steps(); ++n) run.steps.push_back(scheme.advance(n));
  run.fluidSolves = transport.fluidSolves;
  run.dynamicsSolves = transport.dynamicsSolves;
  return run;
}

// Largest error of the positions of every body and DOF against `exact`, relative to the largest
// |x| of that DOF over the run.
template <class Exact>
double maxRelativeError(const CoupledRun& run, Exact exact, int stride = 1) {
  double worst = 0.0;
  for (std::size_t b = 0; b < run.problem.bodies.size(); ++b) {
    for (int j = 0; j < 6; ++j) {
      double peak = 0.0, err = 0.0;
      for (std::size_t n = 0; n < run.steps.size(); ++n) {
        if ((n + 1) % static_cast<std::size_t>(stride) != 0) continue;
        const double x = run.steps[n].kinematics[b].pos[j];
        const double ref = exact(b, j, static_cast<int>(n + 1));
        peak = std::max(peak, std::abs(ref));
        err = std::max(err, std::abs(x - ref));
      }
      if (peak > 0.0) worst = std::max(worst, err / peak);
    }
  }
  return worst;
}

double monolithicError(const CoupledRun& run) {
  const auto& p = run.problem;
  return maxRelativeError(run, [&](std::size_t b, int j, int n) {
    const auto u = static_cast<std::size_t>(j);
    testing::MonolithicNewmark m{p.mass[u] + p.addedMass[u], p.damping[u] + p.addedDamping[u],
                                 p.stiffness[u] + p.addedStiffness[u], p.forcingAmplitude[u],
                                 2.0 * M_PI * p.frequencyOf(b)};
    return m.positionAfter(n, run.settings.dt_s);
  });
}

double analyticError(const CoupledRun& run, int stride) {
  const auto& p = run.problem;
  return maxRelativeError(
      run,
      [&](std::size_t b, int j, int n) {
        const auto u = static_cast<std::size_t>(j);
        testing::AnalyticOscillator a{p.mass[u] + p.addedMass[u], p.damping[u] + p.addedDamping[u],
                                      p.stiffness[u] + p.addedStiffness[u], p.forcingAmplitude[u],
                                      2.0 * M_PI * p.frequencyOf(b)};
        return a.position(n * run.settings.dt_s);
      },
      stride);
}

TEST(CouplingScheme, ImplicitSerialReproducesMonolithicNewmark) {
  const CoupledRun run = runCase("added_mass_implicit.yaml", {});
  EXPECT_LE(monolithicError(run), 1e-6);
  for (const auto& r : run.steps) ASSERT_TRUE(r.converged) << "step " << r.step;
}

TEST(CouplingScheme, ImplicitParallelReproducesMonolithicNewmark) {
  const CoupledRun run = runCase("added_mass_parallel.yaml", {});
  EXPECT_LE(monolithicError(run), 1e-6);
  for (const auto& r : run.steps) ASSERT_TRUE(r.converged) << "step " << r.step;
}

TEST(CouplingScheme, ImplicitConvergesWithSecondOrderToTheExactSolution) {
  // Newmark average acceleration is second order: errors at common times fall 4x per halving.
  std::vector<double> errors;
  for (const auto* dt : {"0.004", "0.002", "0.001"}) {
    const int stride = std::string(dt) == "0.004" ? 1 : std::string(dt) == "0.002" ? 2 : 4;
    errors.push_back(analyticError(
        runCase("added_mass_implicit.yaml", {std::string("run.dt_s=") + dt}), stride));
  }
  const double order1 = std::log2(errors[0] / errors[1]);
  const double order2 = std::log2(errors[1] / errors[2]);
  std::cout << "implicit errors " << errors[0] << " " << errors[1] << " " << errors[2]
            << ", observed orders " << order1 << " " << order2 << "\n";
  EXPECT_NEAR(order1, 2.0, 0.15);
  EXPECT_NEAR(order2, 2.0, 0.15);
}

TEST(CouplingScheme, ExplicitConvergesWithFirstOrder) {
  // The staggered scheme lags the fluid load by one step: an O(dt) error that dominates.
  std::vector<double> errors;
  for (const auto* dt : {"0.004", "0.002", "0.001"}) {
    const int stride = std::string(dt) == "0.004" ? 1 : std::string(dt) == "0.002" ? 2 : 4;
    errors.push_back(analyticError(
        runCase("added_mass_explicit.yaml", {std::string("run.dt_s=") + dt}), stride));
  }
  const double order1 = std::log2(errors[0] / errors[1]);
  const double order2 = std::log2(errors[1] / errors[2]);
  std::cout << "explicit errors " << errors[0] << " " << errors[1] << " " << errors[2]
            << ", observed orders " << order1 << " " << order2 << "\n";
  EXPECT_NEAR(order1, 1.0, 0.2);
  EXPECT_NEAR(order2, 1.0, 0.2);
}

TEST(CouplingScheme, StrongAddedMassPlainIterationDiverges) {
  try {
    runCase("added_mass_strong.yaml", {});
    FAIL() << "constant relaxation 1 with ma/m = 2 must diverge";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("diverged"), std::string::npos) << e.what();
  }
}

TEST(CouplingScheme, StrongAddedMassAitkenAndIqnConvergeAndIqnIsFaster) {
  const CoupledRun aitken = runCase("added_mass_strong.yaml",
                                    {"coupling.acceleration=aitken", "coupling.relaxation=0.3"});
  const CoupledRun iqn = runCase("added_mass_strong.yaml",
                                 {"coupling.acceleration=iqn_ils", "coupling.relaxation=0.3"});
  for (const auto& r : aitken.steps) ASSERT_TRUE(r.converged) << "aitken step " << r.step;
  for (const auto& r : iqn.steps) ASSERT_TRUE(r.converged) << "iqn step " << r.step;
  EXPECT_LE(monolithicError(aitken), 1e-6);
  EXPECT_LE(monolithicError(iqn), 1e-6);
  std::cout << "mean sub-iterations per step, ma/m = 2: aitken " << aitken.meanIterations()
            << ", iqn_ils " << iqn.meanIterations() << "\n";
  EXPECT_LT(iqn.meanIterations(), aitken.meanIterations());
}

TEST(CouplingScheme, NoneModeRunsTheStructureAlone) {
  const CoupledRun run = runCase("added_mass_implicit.yaml", {"coupling.mode=none"});
  const auto& p = run.problem;
  // Without the fluid the structure alone follows its own Newmark solution.
  const double err = maxRelativeError(run, [&](std::size_t b, int j, int n) {
    const auto u = static_cast<std::size_t>(j);
    testing::MonolithicNewmark m{p.mass[u], p.damping[u], p.stiffness[u], p.forcingAmplitude[u],
                                 2.0 * M_PI * p.frequencyOf(b)};
    return m.positionAfter(n, run.settings.dt_s);
  });
  EXPECT_LE(err, 1e-12);
  for (const auto& r : run.steps) {
    EXPECT_EQ(r.iterations, 1u);
    EXPECT_EQ(r.loads[0].force.norm(), 0.0);
  }
}

TEST(CouplingScheme, OneWayAppliesTheLoadsOfTheNominalMotion) {
  // The added-mass fluid on the nominal (zero) motion gives zero load: the structure alone.
  const CoupledRun run = runCase("added_mass_implicit.yaml", {"coupling.mode=one_way"});
  for (const auto& r : run.steps) EXPECT_EQ(r.loads[1].force.norm(), 0.0);
}

// coupling.accept_on_loads (docs/protocol.md §4): the serial scheme accepts once the fluid's
// answer to the dynamics' last motion moves the loads by less than the loads tolerance. On the
// added-mass problem the loads do depend on the motion, so it must still iterate to the same
// fixed point: the monolithic Newmark solution within the same 1e-6 as the default path.
TEST(CouplingScheme, AcceptOnLoadsReproducesMonolithicNewmark) {
  const CoupledRun run = runCase("added_mass_implicit.yaml", {"coupling.accept_on_loads=true"});
  EXPECT_LE(monolithicError(run), 1e-6);
  for (const auto& r : run.steps) ASSERT_TRUE(r.converged) << "step " << r.step;
  const CoupledRun strong = runCase(
      "added_mass_strong.yaml", {"coupling.accept_on_loads=true", "coupling.acceleration=iqn_ils",
                                 "coupling.relaxation=0.3"});
  EXPECT_LE(monolithicError(strong), 1e-6);
  for (const auto& r : strong.steps) ASSERT_TRUE(r.converged) << "strong, step " << r.step;
  // Where the accept on the loads ends a step, the fluid's check of the dynamics' answer replaces
  // a dynamics advance; the default path needs one more dynamics advance in those steps.
  const CoupledRun plain = runCase("added_mass_implicit.yaml", {});
  std::cout << "added mass ma/m = 0.5, fluid/dynamics advances: default " << plain.fluidSolves
            << "/" << plain.dynamicsSolves << ", accept_on_loads " << run.fluidSolves << "/"
            << run.dynamicsSolves << "\n";
  EXPECT_EQ(plain.dynamicsSolves, plain.fluidSolves);
  EXPECT_LT(run.dynamicsSolves, run.fluidSolves);
  EXPECT_LT(run.dynamicsSolves, plain.dynamicsSolves);
}

// Loads that ignore the motion (no added mass, damping or stiffness: the forcing alone) make
// the dynamics' first answer the fixed point: one dynamics advance per step, and the same bits
// as the default path, which needs several sub-iterations to see it.
TEST(CouplingScheme, AcceptOnLoadsTakesOneDynamicsAdvanceWhenTheLoadsIgnoreTheMotion) {
  const std::vector<std::string> decoupled = {"verification.added_mass=[0, 0, 0, 0, 0, 0]",
                                              "verification.added_damping=[0, 0, 0, 0, 0, 0]",
                                              "verification.added_stiffness=[0, 0, 0, 0, 0, 0]"};
  std::vector<std::string> withAccept = decoupled;
  withAccept.push_back("coupling.accept_on_loads=true");
  const CoupledRun plain = runCase("added_mass_implicit.yaml", decoupled);
  const CoupledRun accept = runCase("added_mass_implicit.yaml", withAccept);
  ASSERT_EQ(plain.steps.size(), accept.steps.size());
  EXPECT_EQ(accept.dynamicsSolves, static_cast<int>(accept.steps.size()));
  EXPECT_EQ(accept.fluidSolves, 2 * static_cast<int>(accept.steps.size()));
  EXPECT_GT(plain.dynamicsSolves, 2 * static_cast<int>(plain.steps.size()) - 1);
  for (std::size_t n = 0; n < plain.steps.size(); ++n) {
    ASSERT_TRUE(accept.steps[n].converged) << "step " << n;
    for (std::size_t b = 0; b < plain.steps[n].kinematics.size(); ++b) {
      for (int j = 0; j < 6; ++j) {
        ASSERT_EQ(accept.steps[n].kinematics[b].pos[j], plain.steps[n].kinematics[b].pos[j])
            << "step " << n << " body " << b << " dof " << j;
      }
    }
  }
}

}  // namespace
}  // namespace railcosim::coupler::core
