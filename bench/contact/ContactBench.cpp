// One right-hand-side evaluation of the wheel–rail forces of 16 wheelsets (32 wheels): table
// lookup + Hertz + creep forces per wheel. Issue 3 target: under 20 µs for the 32 wheels.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <memory>

#include "dynamics_node/core/contact/WheelRailContact.hpp"
#include "dynamics_node/core/profiles/Rail60E1.hpp"
#include "dynamics_node/core/profiles/S1002Wheel.hpp"
#include "dynamics_node/core/track/ChinaBallastlessSpectrum.hpp"
#include "dynamics_node/core/track/IrregularityGenerator.hpp"
#include "dynamics_node/core/track/TrackIrregularity.hpp"

using namespace railcosim::dynamics;
using namespace railcosim::dynamics::contact;

namespace {

struct Fixture {
  profiles::S1002Wheel wheel;
  profiles::Rail60E1 rail;
  ContactGeometry geom{wheel, rail, wheel, rail, WheelsetTrackParams{}};
  ContactTable table{geom, ElasticMaterial{}, ContactTableGrid{}};
  std::array<WheelPose, 16> poses;
  Fixture() {
    for (int i = 0; i < 16; ++i) {
      WheelPose& p = poses[static_cast<std::size_t>(i)];
      const double V = 100.0;
      p.speed_mps = V;
      p.yRel_m = 3e-3 * std::sin(0.7 * i);
      p.roll_rad = 2e-4 * std::sin(0.7 * i);
      p.zRel_m = -0.12e-3;  // about 70 kN per wheel on the tread
      p.velocity_mps = Eigen::Vector3d(V, 0.01 * std::cos(0.3 * i), 0.0);
      p.angularVelocity_rps = Eigen::Vector3d(0.0, V / 0.46, 1e-3 * i);
    }
  }
};

Fixture& fixture() {
  static Fixture f;  // built once: the table is precomputed before the time integration
  return f;
}

void rhs32(benchmark::State& state, CreepModel model) {
  Fixture& f = fixture();
  ContactForceParams prm;
  prm.model = model;
  const WheelRailContact contact(f.table, prm);
  for (auto _ : state) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& p : f.poses) {
      sum += contact.evaluate(Side::Left, p).force_N;
      sum += contact.evaluate(Side::Right, p).force_N;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["wheels"] = 32;
  state.counters["per_wheel_ns"] =
      benchmark::Counter(32.0 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Rhs32Wheels_ShenHedrickElkins(benchmark::State& s) {
  rhs32(s, CreepModel::ShenHedrickElkins);
}
void BM_Rhs32Wheels_Linear(benchmark::State& s) {
  rhs32(s, CreepModel::Linear);
}
void BM_Rhs32Wheels_Fastsim12x12(benchmark::State& s) {
  rhs32(s, CreepModel::Fastsim);
}

// Irregularity of both rails at 16 wheelset positions (the other per-RHS track input).
void BM_TrackAt16Wheelsets(benchmark::State& state) {
  track::GenerationParams gp;
  gp.length_m = 5000.0;
  const track::TrackIrregularity t(
      track::IrregularityGenerator::generate(track::ChinaBallastlessSpectrum{}, gp));
  double x = 10.0;
  for (auto _ : state) {
    double acc = 0.0;
    for (int i = 0; i < 16; ++i) acc += t.at(x + 2.5 * i).zLeft_m;
    benchmark::DoNotOptimize(acc);
    x += 0.1;
  }
}

}  // namespace

BENCHMARK(BM_Rhs32Wheels_ShenHedrickElkins)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rhs32Wheels_Linear)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rhs32Wheels_Fastsim12x12)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackAt16Wheelsets)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
