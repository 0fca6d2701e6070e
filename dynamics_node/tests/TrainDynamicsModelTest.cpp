// Tests of the N-car model in the dynamics role (issue 4): static equilibrium, no settling
// transient, bit-identical redo, load input path, response to the default irregularities.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "common/core/StateReader.hpp"
#include "common/core/StateWriter.hpp"
#include "dynamics_node/core/vehicle/TrainDynamicsModel.hpp"
#include "dynamics_node/tests/VehicleTestSupport.hpp"

namespace railcosim::dynamics::vehicle {
namespace {

using vehicle::TrainDynamicsModel;

std::unique_ptr<TrainDynamicsModel> model(const config::DynamicsCase& dc, bool irregular) {
  return std::make_unique<TrainDynamicsModel>(
      dc.train, test::sharedWheelRail(),
      irregular ? app::makeIrregularity(dc.irregularity) : nullptr, dc.settings);
}

void step(TrainDynamicsModel& m, std::uint32_t n, double dt, const core::LoadSet& loads) {
  const core::StepInfo s{n, 0, n * dt, dt};
  m.saveCheckpoint();
  m.setInputs(loads);
  m.advance(s);
  m.acceptStep(s);
}

// Wheel loads carry the train's weight; symmetric car on straight ideal track: equal loads
// left/right and on every wheel of a car (bogies centred, CG midway).
TEST(TrainDynamicsModel, StaticEquilibriumCarriesTheWeight) {
  const config::DynamicsCase dc = test::paperCase();
  auto m = model(dc, false);
  const auto& v = dc.train.vehicle;
  const double carMass =
      v.carBody.mass_kg + 2 * v.bogie.mass_kg + 4 * v.wheelset.mass_kg + 8 * v.axleBoxMass_kg;
  const double weight = 3 * carMass * dc.train.gravity_m_s2;
  double sum = 0.0;
  const auto rec = m->wheelForces();
  ASSERT_EQ(rec.size(), 24u);
  for (const auto& r : rec) sum += r.force.force_N.z();
  EXPECT_NEAR(sum, weight, 1e-9 * weight);
  for (std::size_t w = 0; w < rec.size(); w += 2) {
    EXPECT_NEAR(rec[w].force.force_N.z(), rec[w + 1].force.force_N.z(), 1e-6 * weight / 24)
        << "wheelset " << w / 2;
    EXPECT_NEAR(rec[w].force.force_N.z(), weight / 24, 1e-4 * weight / 24) << "wheel " << w;
    EXPECT_NEAR(rec[w].force.force_N.y(), -rec[w + 1].force.force_N.y(), 1e-6 * weight / 24);
  }
  // outputs() before any step: the equilibrium itself.
  for (const auto& b : m->outputs()) {
    EXPECT_LT(b.pos.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(b.acc.cwiseAbs().maxCoeff(), 1e-6);
  }
}

// No settling transient: on the ideal track the train stays at its equilibrium.
TEST(TrainDynamicsModel, IdealTrackStaysAtEquilibrium) {
  const config::DynamicsCase dc = test::paperCase();
  auto m = model(dc, false);
  const core::LoadSet zero(3);
  for (std::uint32_t n = 0; n < 100; ++n) step(*m, n, dc.dt_s, zero);
  for (const auto& b : m->outputs()) {
    EXPECT_LT(b.pos.head<3>().cwiseAbs().maxCoeff(), 1e-7);  // [m]
    EXPECT_LT(b.acc.head<3>().cwiseAbs().maxCoeff(), 1e-4);  // [m/s²]
  }
}

// Redo from the checkpoint with the same input is bit-identical, also after an attempt with a
// different input (the coupler's sub-iterations).
TEST(TrainDynamicsModel, RedoFromCheckpointIsBitIdentical) {
  const config::DynamicsCase dc = test::paperCase();
  auto m = model(dc, true);
  const core::LoadSet zero(3);
  // Into the irregularity: the ramp starts at the leading wheelset.
  for (std::uint32_t n = 0; n < 150; ++n) step(*m, n, dc.dt_s, zero);
  core::LoadSet a(3), b(3);
  a[2].force = Eigen::Vector3d(100.0, 2000.0, 9000.0);
  a[2].moment = Eigen::Vector3d(500.0, -3000.0, 800.0);
  b[2].force = Eigen::Vector3d(0.0, -4000.0, 1000.0);
  const core::StepInfo s{150, 0, 150 * dc.dt_s, dc.dt_s};
  m->saveCheckpoint();
  m->setInputs(a);
  m->advance(s);
  const Eigen::VectorXd first = m->state();
  const auto outFirst = m->outputs();
  m->restoreCheckpoint();
  m->setInputs(b);
  m->advance(s);
  EXPECT_NE(m->state(), first);
  m->restoreCheckpoint();
  m->setInputs(a);
  m->advance(s);
  const Eigen::VectorXd redo = m->state();
  ASSERT_EQ(redo.size(), first.size());
  EXPECT_EQ(std::memcmp(redo.data(), first.data(), sizeof(double) * redo.size()), 0);
  const auto outRedo = m->outputs();
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(std::memcmp(outRedo[c].acc.data(), outFirst[c].acc.data(), sizeof(double) * 6), 0);
  }
}

// A model restored from a checkpoint taken after an accepted step continues bit-identically with
// the uninterrupted one (the stage predictor's history, committed at acceptStep, is part of the
// integrator state; docs/vehicle.md §5), and that history really shortens the Newton iteration:
// fewer iterations per step than from a fresh model (no history) over the same steps.
TEST(TrainDynamicsModel, RestoredStateContinuesBitIdenticallyWithThePredictorHistory) {
  const config::DynamicsCase dc = test::paperCase();
  auto a = model(dc, true);
  const core::LoadSet zero(3);
  for (std::uint32_t n = 0; n < 150; ++n) step(*a, n, dc.dt_s, zero);
  core::StateWriter out("tag", 150);
  a->saveState(out);
  const long newtonBefore = a->integratorStats().newtonIterations;
  for (std::uint32_t n = 150; n < 170; ++n) step(*a, n, dc.dt_s, zero);
  const double withHistory =
      static_cast<double>(a->integratorStats().newtonIterations - newtonBefore) / 20.0;

  auto b = model(dc, true);
  core::StateReader in(out.bytes(), "test", "tag", 150);
  b->restoreState(in);
  in.finish();
  for (std::uint32_t n = 150; n < 170; ++n) step(*b, n, dc.dt_s, zero);
  ASSERT_EQ(b->state().size(), a->state().size());
  EXPECT_EQ(std::memcmp(b->state().data(), a->state().data(), sizeof(double) * a->state().size()),
            0);

  // The same 20 steps without history (setState drops it before every step).
  auto c = model(dc, true);
  core::StateReader in2(out.bytes(), "test", "tag", 150);
  c->restoreState(in2);
  const long newtonC = c->integratorStats().newtonIterations;
  for (std::uint32_t n = 150; n < 170; ++n) {
    c->setState(c->state());
    step(*c, n, dc.dt_s, zero);
  }
  const double withoutHistory =
      static_cast<double>(c->integratorStats().newtonIterations - newtonC) / 20.0;
  EXPECT_LT(withHistory, 0.9 * withoutHistory)
      << "Newton iterations per step, with " << withHistory << ", without " << withoutHistory;
  // Both are solutions of the same steps to the Newton tolerance.
  EXPECT_LT((c->state() - a->state()).cwiseAbs().maxCoeff(), 1e-6);
}

// A constant upward force on one car body lifts it by F / k_v, k_v the series stiffness of the
// air springs and primary springs (sign and path of the load input): exactly as an initial load
// (loaded equilibrium), on average over two bounce periods as a load applied from rest. One car.
TEST(TrainDynamicsModel, ConstantLiftRaisesTheCarBodyStatically) {
  config::DynamicsCase dc = test::paperCase();
  dc.train.cars.resize(1);
  auto m = model(dc, false);
  const auto& v = dc.train.vehicle;
  const double kAir = 2 * v.airSpring.stiffness_N_m.z();
  const double kPrimary = 4 * v.primarySpring.stiffness_N_m.z();
  const double kv = 2.0 / (1.0 / kAir + 1.0 / kPrimary);
  core::LoadSet lift(1);
  lift[0].force.z() = 10000.0;
  // As the initial load: the run starts in the loaded equilibrium (issue 12 item 5).
  m->setInitialInputs(lift);
  const int iz = m->system().frames()[static_cast<std::size_t>(m->layout().cars[0].body)].dof[2];
  const double rise = m->state()[iz] - m->equilibrium()[iz];
  std::printf("static rise %.2f mm, F/k_v %.2f mm\n", rise * 1e3, 10000.0 / kv * 1e3);
  EXPECT_NEAR(rise, 10000.0 / kv, 0.02 * 10000.0 / kv);  // model 13.62 mm vs 13.73 mm
  // As a load applied from rest at t = 0 (ramped over the first step): the body oscillates
  // about the same static rise; light damping (ζ ≈ 0.1) biases the two-period average by a few
  // per cent.
  auto m2 = model(dc, false);
  m2->setInitialInputs(core::LoadSet(1));
  const double period = 2 * std::acos(-1.0) / std::sqrt(kv / v.carBody.mass_kg);
  const auto total = static_cast<std::uint32_t>(std::lround(2 * period / dc.dt_s));
  double mean = 0.0;
  for (std::uint32_t n = 0; n < total; ++n) {
    step(*m2, n, dc.dt_s, lift);
    mean += m2->outputs()[0].pos[2];
  }
  mean /= total;
  EXPECT_NEAR(mean, rise, 0.06 * rise);
}

// Issue 12 item 5: the run starts in the static equilibrium under the initial (step −1) loads,
// so steady aerodynamic loads excite nothing. Loads of the open-air part of the coupled paper run
// (docs/vehicle.md §8: lift head −5.5 kN, middle −1.9 kN, tail +13.8 kN; drag, pitch moments,
// small side force, roll and yaw moments to load every car-body coordinate), held constant, ideal
// track: max |a_z| at every car-body CG and floor point over the first 1 s <= 0.01 m/s² (the
// issue's criterion; without the loaded equilibrium the tail starts at 13.8 kN / 38.9 t =
// 0.35 m/s²). The state stands lifted against the unloaded equilibrium; the outputs are
// measured from this loaded start, so they stay 0 (no jump from the step −1 outputs).
TEST(TrainDynamicsModel, SteadyInitialLoadsStartAndStayAtRest) {
  const config::DynamicsCase dc = test::paperCase();
  auto m = model(dc, false);
  core::LoadSet loads(3);
  const double lift[3] = {-5500.0, -1900.0, 13800.0};
  const double pitch[3] = {-30000.0, 5000.0, 40000.0};
  for (std::size_t c = 0; c < 3; ++c) {
    loads[c].force = Eigen::Vector3d(-3000.0, 500.0, lift[c]);
    loads[c].moment = Eigen::Vector3d(1000.0, pitch[c], 2000.0);
  }
  m->setInitialInputs(loads);
  double maxAz = 0.0;
  for (const auto& b : m->outputs()) maxAz = std::max(maxAz, std::fabs(b.acc[2]));
  EXPECT_LT(maxAz, 1e-6) << "loaded equilibrium";
  const auto& tailDof =
      m->system().frames()[static_cast<std::size_t>(m->layout().cars[2].body)].dof;
  const double z0 = m->state()[tailDof[2]] - m->equilibrium()[tailDof[2]];
  EXPECT_LT(std::fabs(m->outputs()[2].pos[2]), 1e-12);
  const auto steps = static_cast<std::uint32_t>(std::lround(1.0 / dc.dt_s));
  for (std::uint32_t n = 0; n < steps; ++n) {
    step(*m, n, dc.dt_s, loads);
    const auto out = m->outputs();
    const auto ch = m->channelValues();
    for (std::size_t c = 0; c < 3; ++c) {
      maxAz = std::max(maxAz, std::fabs(out[c].acc[2]));
      for (std::size_t k = 0; k < 3; ++k) {
        maxAz = std::max(maxAz, std::fabs(ch[ch.size() / 3 * c + k]));  // floor front/mid/rear
      }
    }
  }
  std::printf("max |a_z| over 1 s: %.3g m/s^2, tail static lift %.2f mm\n", maxAz, z0 * 1e3);
  EXPECT_LT(maxAz, 0.01);
  EXPECT_GT(z0, 0.010);  // the tail's 13.8 kN lift on ~0.73 MN/m
  for (const auto& b : m->outputs()) EXPECT_LT(b.pos.cwiseAbs().maxCoeff(), 1e-6);  // at rest
}

// Paper §4: car-body vertical accelerations peak at 0.1–0.3 m/s², vertical displacements of
// 5–16 mm. TB/T 3352 irregularities (case default, seed 1), 360 km/h, 3 cars; evaluated after the
// fade-in has passed the whole train (t > 1 s), window 1–4.5 s (shortened from the paper's 7.5 s
// for CI time).
TEST(TrainDynamicsModel, ResponseToDefaultIrregularitiesIsInThePaperRangeAndSafe) {
  config::DynamicsCase dc = test::paperCase();
  auto m = model(dc, true);
  const core::LoadSet zero(3);
  const auto steps = static_cast<std::uint32_t>(std::lround(4.5 / dc.dt_s));
  for (std::uint32_t n = 0; n < steps; ++n) step(*m, n, dc.dt_s, zero);
  const auto summary = m->summary();
  double peak = 0.0;
  for (const auto& c : summary) {
    std::printf(
        "%s: az mid peak %.3f rms %.3f m/s^2, |z| max %.1f mm, |y| max %.1f mm, "
        "Sperling vertical %.2f lateral %.2f\n",
        c.name.c_str(), c.maxAbsVerticalAcc_m_s2, c.rmsVerticalAcc_m_s2,
        c.maxAbsVerticalDisp_m * 1e3, c.maxAbsLateralDisp_m * 1e3, c.sperlingVertical[1],
        c.sperlingLateral[1]);
    EXPECT_GT(c.maxAbsVerticalAcc_m_s2, 0.05) << c.name;
    EXPECT_LT(c.maxAbsVerticalAcc_m_s2, 0.3) << c.name;
    EXPECT_GT(c.rmsVerticalAcc_m_s2, 0.01) << c.name;
    EXPECT_LT(c.rmsVerticalAcc_m_s2, 0.15) << c.name;
    EXPECT_LT(c.maxAbsVerticalDisp_m, 0.016) << c.name;
    EXPECT_GT(c.sperlingVertical[1], 1.0) << c.name;  // GB/T 5599: < 2.5 excellent
    EXPECT_LT(c.sperlingVertical[1], 2.5) << c.name;
    peak = std::max(peak, c.maxAbsVerticalAcc_m_s2);
    // Running safety on the flexible slab track (issue 12 "What it must show"; GB/T 5599 /
    // EN 14363 limits): derailment quotient Q/P <= 0.8, wheelset lateral force below the
    // Prud'homme limit 10 kN + P0/3, every wheel loaded. On the rigid track the same window gave
    // Q/P up to 2.06 and ΣY up to 108.8 kN (docs/contact.md §8). ΔP/P is printed, not bounded:
    // raw, it misses the 0.6 target through the P2 resonance (docs/contact.md §9).
    std::printf(
        "%s: max Q/P %.3f, max dP/P %.3f, max wheelset lateral force %.1f kN (limit %.1f), "
        "min P %.1f kN\n",
        c.name.c_str(), c.maxDerailmentQuotient, c.maxUnloadingRatio,
        c.maxWheelsetLateralForce_N * 1e-3, c.wheelsetLateralLimit_N * 1e-3,
        c.minWheelLoad_N * 1e-3);
    EXPECT_LE(c.maxDerailmentQuotient, 0.8) << c.name;
    EXPECT_LT(c.maxWheelsetLateralForce_N, c.wheelsetLateralLimit_N) << c.name;
    EXPECT_GT(c.minWheelLoad_N, 0.0) << c.name;
    // The same forces as a track test assesses them (EN 14363:2016 §7.5: 20 Hz low-pass, Y/Q and
    // ΣY as 2 m sliding means; docs/contact.md §10), against the issue-12 limits: (Y/Q)_2m <= 0.8,
    // ΔQ/Q0 <= 0.6, (ΣY)_2m below Prud'homme, Q > 0. The P2 swings (45–50 Hz) that set the raw
    // ΔP/P lie above the filter; what is left is the low-frequency unloading. Lower bounds: the
    // assessment sees the irregularities (this window, 2026-12-22: (Y/Q)_2m 0.30–0.33, ΔQ/Q0
    // 0.22–0.25, (ΣY)_2m 23.9–25.7 kN, min Q 49.2 kN; raw ΔP/P 0.64–0.68).
    std::printf(
        "%s: EN 14363: (Y/Q)_2m %.3f, dQ/Q0 (20 Hz) %.3f, (SumY)_2m %.1f kN, min Q (20 Hz) "
        "%.1f kN\n",
        c.name.c_str(), c.derailmentQuotient2m, c.unloadingRatio20Hz,
        c.wheelsetLateralForce2m_N * 1e-3, c.minWheelLoad20Hz_N * 1e-3);
    EXPECT_LE(c.derailmentQuotient2m, 0.8) << c.name;
    EXPECT_LE(c.unloadingRatio20Hz, 0.6) << c.name;
    EXPECT_LT(c.wheelsetLateralForce2m_N, c.wheelsetLateralLimit_N) << c.name;
    EXPECT_GT(c.minWheelLoad20Hz_N, 0.0) << c.name;
    EXPECT_LT(c.unloadingRatio20Hz, c.maxUnloadingRatio) << c.name;
    EXPECT_LT(c.derailmentQuotient2m, c.maxDerailmentQuotient) << c.name;
    EXPECT_GT(c.unloadingRatio20Hz, 0.1) << c.name;
    EXPECT_GT(c.derailmentQuotient2m, 0.1) << c.name;
  }
  EXPECT_GT(peak, 0.1);
}

}  // namespace
}  // namespace railcosim::dynamics::vehicle
