// The fluid model in its coupling role: checkpoint/redo, loads in the paper's case (paper §4,
// Figs. 13–14, Table 2), grid convergence of the per-car loads, aerodynamic damping of heave.
#include "fluid_node/core/TunnelFluidModel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "common/config/CaseDocument.hpp"
#include "fluid_node/config/FluidCaseReader.hpp"

namespace railcosim::fluid::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

config::FluidCase paperCase() {
  return config::readFluidCase(railcosim::config::CaseDocument::fromFile(
      std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/base.yaml"));
}

railcosim::core::StepInfo stepAt(std::uint32_t n, double dt) {
  return {n, 0, static_cast<double>(n) * dt, dt};
}

bool sameBits(const railcosim::core::LoadSet& a, const railcosim::core::LoadSet& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::memcmp(a[k].force.data(), b[k].force.data(), 3 * sizeof(double)) != 0) return false;
    if (std::memcmp(a[k].moment.data(), b[k].moment.data(), 3 * sizeof(double)) != 0) return false;
  }
  return true;
}

railcosim::core::KinematicsSet wobble(std::size_t cars, double t, double amplitude) {
  railcosim::core::KinematicsSet k(cars);
  for (std::size_t c = 0; c < cars; ++c) {
    const double ph = 1.3 * static_cast<double>(c);
    for (int d = 0; d < 6; ++d) {
      const double a = amplitude * (d < 3 ? 1.0 : 0.001);
      k[c].pos[d] = a * std::sin(7.0 * t + ph + d);
      k[c].vel[d] = 7.0 * a * std::cos(7.0 * t + ph + d);
      k[c].acc[d] = -49.0 * a * std::sin(7.0 * t + ph + d);
    }
  }
  return k;
}

// The coupler redoes each step from its checkpoint with new kinematics; a redo with the same
// inputs must give bit-identical loads, flow and lag/buffeting states (CoupledModel contract).
TEST(TunnelFluidModelTest, RedoFromCheckpointIsBitIdentical) {
  config::FluidCase fc = paperCase();
  fc.spec.train.nose_start_x_m = -5.0;  // in the tunnel after 0.05 s
  fc.spec.loads.buffeting.enabled = true;
  TunnelFluidModel model(fc.spec);
  const std::size_t cars = fc.spec.train.cars.size();
  const double dt = fc.dt_s;
  for (std::uint32_t n = 0; n < 300; ++n) {
    const railcosim::core::StepInfo step = stepAt(n, dt);
    model.saveCheckpoint();
    railcosim::core::LoadSet first;
    for (int k = 0; k < 3; ++k) {  // sub-iterations with changing kinematics
      model.restoreCheckpoint();
      model.setInputs(wobble(cars, step.endTime(), 0.01 * (k + 1)));
      model.advance(step);
      if (k == 0) first = model.outputs();
    }
    const railcosim::core::LoadSet last = model.outputs();
    if (n == 150) {
      EXPECT_FALSE(sameBits(first, last)) << "different kinematics must change the loads";
    }
    model.restoreCheckpoint();
    model.setInputs(wobble(cars, step.endTime(), 0.03));
    model.advance(step);
    ASSERT_TRUE(sameBits(model.outputs(), last)) << "step " << n;
    model.acceptStep(step);
  }
  // A second model fed the final iterate only reproduces the same history bit for bit.
  TunnelFluidModel fresh(fc.spec);
  for (std::uint32_t n = 0; n < 300; ++n) {
    const railcosim::core::StepInfo step = stepAt(n, dt);
    fresh.saveCheckpoint();
    fresh.setInputs(wobble(cars, step.endTime(), 0.03));
    fresh.advance(step);
    fresh.acceptStep(step);
  }
  EXPECT_TRUE(sameBits(fresh.outputs(), model.outputs()));
  EXPECT_EQ(fresh.channelValues(), model.channelValues());
  EXPECT_EQ(model.channelCatalog().size(), model.channelValues().size());
}

// The look-ahead (afterAnswer: the next step's flow computed while the coupler waits for the
// dynamics) changes nothing: a model called as the node calls it (afterAnswer after every
// answer, redos included) gives the same bits in every output and channel as one never called,
// over 300 steps into the tunnel (the wave and the portal passage are in it), with kinematics
// that change the loads every sub-iteration. Steps start at t = n·dt as the coupler sends them
// (docs/protocol.md §4), and then the look-ahead is taken by every step after the first. From
// step 200 on, one step of dt/2 and steps that start where the last one ended: the look-ahead
// of the old dt and of the other convention is then not taken (a miss costs a flow solve), and
// the bits stay the same.
TEST(TunnelFluidModelTest, LookAheadOfTheNextStepsFlowIsBitIdentical) {
  config::FluidCase fc = paperCase();
  fc.spec.train.nose_start_x_m = -5.0;  // in the tunnel after 0.05 s
  fc.spec.loads.buffeting.enabled = true;
  TunnelFluidModel plain(fc.spec), ahead(fc.spec);
  const std::size_t cars = fc.spec.train.cars.size();
  double t = 0.0;
  int taken = 0;
  for (std::uint32_t n = 0; n < 300; ++n) {
    railcosim::core::StepInfo step;
    step.step = n;
    step.t_s = n < 200 ? static_cast<double>(n) * fc.dt_s : t;
    step.dt_s = n == 200 ? 0.5 * fc.dt_s : fc.dt_s;
    for (TunnelFluidModel* m : {&plain, &ahead}) {
      m->saveCheckpoint();
      for (int k = 0; k < 2; ++k) {
        m->restoreCheckpoint();
        m->setInputs(wobble(cars, step.endTime(), 0.01 * (k + 1)));
        const bool pending = m == &ahead && ahead.lookAheadPending();
        m->advance(step);
        if (m == &ahead && k == 0 && pending && !ahead.lookAheadPending()) ++taken;
        if (m == &ahead && k == 0 && n >= 1 && n < 200) {
          EXPECT_FALSE(ahead.lookAheadPending()) << "step " << n << ": look-ahead not taken";
        }
        if (m == &ahead) m->afterAnswer();
      }
      m->acceptStep(step);
    }
    ASSERT_TRUE(sameBits(plain.outputs(), ahead.outputs())) << "step " << n;
    ASSERT_EQ(plain.channelValues(), ahead.channelValues()) << "step " << n;
    t = step.endTime();
  }
  EXPECT_EQ(taken, 199);  // steps 1..199; none from step 200 on (off the n·dt grid by dt/2)
}

struct Passage {
  std::vector<double> t;
  std::vector<railcosim::core::LoadSet> loads;
};

Passage runNominal(const config::FluidCase& fc, double tEnd) {
  TunnelFluidModel model(fc.spec);
  Passage p;
  const railcosim::core::KinematicsSet still(fc.spec.train.cars.size());
  const auto steps = static_cast<std::uint32_t>(std::llround(tEnd / fc.dt_s));
  for (std::uint32_t n = 0; n < steps; ++n) {
    const railcosim::core::StepInfo step = stepAt(n, fc.dt_s);
    model.setInputs(still);
    model.advance(step);
    p.t.push_back(step.endTime());
    p.loads.push_back(model.outputs());
  }
  return p;
}

double meanOver(const Passage& p, std::size_t car, int comp, double t0, double t1) {
  double s = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < p.t.size(); ++k) {
    if (p.t[k] >= t0 && p.t[k] <= t1) {
      s += p.loads[k][car].force[comp];
      ++n;
    }
  }
  return s / n;
}

double rangeOver(const Passage& p, std::size_t car, int comp, double t0, double t1) {
  double lo = 1e300;
  double hi = -1e300;
  for (std::size_t k = 0; k < p.t.size(); ++k) {
    if (p.t[k] >= t0 && p.t[k] <= t1) {
      lo = std::min(lo, p.loads[k][car].force[comp]);
      hi = std::max(hi, p.loads[k][car].force[comp]);
    }
  }
  return hi - lo;
}

// The paper's case, aerodynamics only (paper §4.1, Fig. 13a "aerodynamic loads as known loads"):
// head car under downforce and tail car lifted while in the tunnel, and a step change in the
// lifts of all cars while the head car leaves the exit portal. "Step": the lift range while the
// head car crosses the exit (plus 0.1 s for the wave to run along the train) is at least 5 % of
// the car's mean in-tunnel lift and at least 3× the smallest range over any equally long window
// of steady running with the whole train inside.
TEST(TunnelFluidModelTest, PaperCaseLiftSignsAndExitStep) {
  const config::FluidCase fc = paperCase();
  const TrainSpec& tr = fc.spec.train;
  const Passage p = runNominal(fc, fc.t_end_s);
  const double u = tr.speed_m_s;
  const double tailIn = (tr.length_m() - tr.nose_start_x_m) / u;
  const double noseOut = (fc.spec.tunnel.length_m - tr.nose_start_x_m) / u;
  const double headOut = noseOut + tr.cars[0].length_m / u;
  std::printf("whole train inside %.3f–%.3f s; head car crosses the exit %.3f–%.3f s\n", tailIn,
              noseOut, noseOut, headOut);
  const double window = headOut + 0.1 - noseOut;
  for (std::size_t c = 0; c < tr.cars.size(); ++c) {
    const double mean = meanOver(p, c, 2, tailIn, noseOut);
    const double step = rangeOver(p, c, 2, noseOut, headOut + 0.1);
    double quiet = 1e300;
    for (double t0 = tailIn; t0 + window <= noseOut; t0 += 0.05) {
      quiet = std::min(quiet, rangeOver(p, c, 2, t0, t0 + window));
    }
    std::printf(
        "%-6s mean lift in tunnel %8.0f N, open air %8.0f N; change at head exit %6.0f N "
        "(quietest in-tunnel window %5.0f N)\n",
        tr.cars[c].name.c_str(), mean, p.loads.front()[c].force[2], step, quiet);
    EXPECT_GT(step, 0.05 * std::fabs(mean)) << tr.cars[c].name;
    EXPECT_GT(step, 3.0 * quiet) << tr.cars[c].name;
  }
  EXPECT_LT(meanOver(p, 0, 2, tailIn, noseOut), 0.0);
  EXPECT_GT(meanOver(p, 2, 2, tailIn, noseOut), 0.0);
  EXPECT_LT(meanOver(p, 0, 2, 0.0, fc.t_end_s), 0.0);
  EXPECT_GT(meanOver(p, 2, 2, 0.0, fc.t_end_s), 0.0);
  // Drag: open-air coefficients of paper Table 2 before the portal; larger in the tunnel.
  const double q = 0.5 * fc.spec.atmosphere.density() * u * u;
  for (std::size_t c = 0; c < tr.cars.size(); ++c) {
    const double cdOpen = -p.loads.front()[c].force[0] / (q * tr.area_m2);
    const double cdTunnel = -meanOver(p, c, 0, tailIn, noseOut) / (q * tr.area_m2);
    std::printf("%-6s C_d open air %.3f (Table 2 medium: %.3f), in tunnel %.3f\n",
                tr.cars[c].name.c_str(), cdOpen, fc.spec.loads.cars[c].drag_open, cdTunnel);
    EXPECT_NEAR(cdOpen, fc.spec.loads.cars[c].drag_open, 1e-9);
    EXPECT_GT(cdTunnel, cdOpen);
  }
}

// Grid convergence of the per-car loads over three cell sizes (cf. paper Table 2: coarse, medium,
// fine): mean drag and lift of each car while the whole train is in the tunnel, at the default
// cell size (0.5 m), twice it and half of it. The run stops when the nose reaches the exit (the
// part of the passage the means cover) to keep the test fast. The tail car's drag is the small
// difference of friction and pressure recovery over its 7 m tail and converges slowest.
TEST(TunnelFluidModelTest, PerCarLoadsConvergeWithCellSize) {
  config::FluidCase fc = paperCase();
  const TrainSpec& tr = fc.spec.train;
  const double tailIn = (tr.length_m() - tr.nose_start_x_m) / tr.speed_m_s;
  const double noseOut = (fc.spec.tunnel.length_m - tr.nose_start_x_m) / tr.speed_m_s;
  const std::vector<double> sizes{1.0, 0.5, 0.25};
  std::vector<std::vector<double>> drag(sizes.size()), lift(sizes.size());
  for (std::size_t g = 0; g < sizes.size(); ++g) {
    fc.spec.numerics.cell_size_m = sizes[g];
    const Passage p = runNominal(fc, noseOut);
    for (std::size_t c = 0; c < tr.cars.size(); ++c) {
      drag[g].push_back(meanOver(p, c, 0, tailIn, noseOut));
      lift[g].push_back(meanOver(p, c, 2, tailIn, noseOut));
    }
  }
  for (std::size_t c = 0; c < tr.cars.size(); ++c) {
    const double d21 = std::fabs(drag[0][c] - drag[1][c]);
    const double d10 = std::fabs(drag[1][c] - drag[2][c]);
    const double order = std::log2(d21 / d10);
    const double l10 = std::fabs(lift[1][c] - lift[2][c]);
    std::printf(
        "%-6s drag %.0f / %.0f / %.0f N (%.2f / %.2f / %.2f m), observed order %.2f, "
        "finest change %.1f %%; lift %.0f / %.0f / %.0f N\n",
        tr.cars[c].name.c_str(), drag[0][c], drag[1][c], drag[2][c], sizes[0], sizes[1], sizes[2],
        order, 100.0 * d10 / std::fabs(drag[2][c]), lift[0][c], lift[1][c], lift[2][c]);
    EXPECT_LT(d10, d21) << tr.cars[c].name;
    EXPECT_GT(order, 1.5) << tr.cars[c].name;
    EXPECT_LT(d10, 0.03 * std::fabs(drag[2][c])) << tr.cars[c].name;
    EXPECT_LT(l10, 0.005 * std::fabs(lift[2][c])) << tr.cars[c].name;
  }
}

// A car body oscillating in heave z = Z sin ωt in still air (open air, train at speed V) feels
// F_z = H(ω)·(−k z − c ż) with c = ½ρAV(C_L,α + C_D), k = −qA·C_L,z and the admittance lag
// H = 1/(1 + iωτ); the work per cycle is W = −πωZ²(c − τk)/(1 + ω²τ²) (derivation in
// docs/fluid.md; damping form c after references.md "quasi-steady loads"). W < 0 is aerodynamic
// damping; c ∝ V and k ∝ V², so W does not scale simply with V — the test checks the simulated W
// against the formula at two speeds.
TEST(TunnelFluidModelTest, HeaveOscillationIsAerodynamicallyDamped) {
  const double z0 = 0.005;
  const double f = 1.0;  // car-body bounce 0.9–1.2 Hz (references.md)
  const double w = 2 * kPi * f;
  const double dt = 0.001;
  std::vector<double> work, expected;
  for (double speed : {50.0, 100.0}) {
    config::FluidCase fc = paperCase();
    fc.spec.environment = EnvironmentKind::OpenAir;
    fc.spec.train.speed_m_s = speed;
    CarAeroCoefficients& cc = fc.spec.loads.cars[0];
    cc.lift_per_heave_per_m = -0.1;  // exercises the pose term and its interplay with the lag
    const double tau = fc.spec.loads.admittance_time_constant_s;
    TunnelFluidModel model(fc.spec);
    const std::size_t cars = fc.spec.train.cars.size();
    double wk = 0.0;
    double prevF = 0.0;
    double prevV = 0.0;
    const int perCycle = static_cast<int>(std::lround(1.0 / (f * dt)));
    for (int n = 0; n < 3 * perCycle; ++n) {
      const double t = (n + 1) * dt;
      railcosim::core::BodyMotion heave;
      heave.pos[2] = z0 * std::sin(w * t);
      heave.vel[2] = z0 * w * std::cos(w * t);
      heave.acc[2] = -z0 * w * w * std::sin(w * t);
      railcosim::core::KinematicsSet k{heave};
      k.resize(cars);
      model.saveCheckpoint();
      model.setInputs(k);
      model.advance(stepAt(static_cast<std::uint32_t>(n), dt));
      model.acceptStep(stepAt(static_cast<std::uint32_t>(n), dt));
      const double force = model.outputs()[0].force[2];
      if (n >= perCycle) wk += 0.5 * (force * heave.vel[2] + prevF * prevV) * dt;  // cycles 2–3
      prevF = force;
      prevV = heave.vel[2];
    }
    wk /= 2.0;
    const double rho = fc.spec.atmosphere.density();
    const double area = fc.spec.train.area_m2;
    const double q = 0.5 * rho * speed * speed;
    const double c = 0.5 * rho * area * speed * (cc.lift_slope_per_rad + cc.drag_open);
    const double kStiff = -q * area * cc.lift_per_heave_per_m;
    const double wModel = -kPi * w * z0 * z0 * (c - tau * kStiff) / (1 + w * w * tau * tau);
    std::printf("V = %5.1f m/s: work per heave cycle %.5f J (model %.5f J), c = %.1f N s/m\n",
                speed, wk, wModel, c);
    work.push_back(wk);
    expected.push_back(wModel);
  }
  for (std::size_t i = 0; i < work.size(); ++i) {
    EXPECT_LT(work[i], 0.0);
    EXPECT_NEAR(work[i], expected[i], 0.01 * std::fabs(expected[i]));
  }
  EXPECT_NEAR(work[1] / work[0], expected[1] / expected[0], 0.01 * expected[1] / expected[0]);
  EXPECT_GT(work[1] / work[0], 1.5);  // faster → more damping
}

}  // namespace
}  // namespace railcosim::fluid::core
