// Wall time per simulated second of the vehicle–track model (issue 4 target: faster than real
// time for 3 cars on one core): the paper's case (360 km/h, TB/T 3352 irregularities, no loads),
// dt = 1 ms coupling steps through the DynamicsModel calls the coupler makes (checkpoint,
// restore, setInputs, advance, outputs, acceptStep), for 3 and 8 cars and 1 and 2 ESDIRK steps
// per coupling step. Model construction (contact table ~1 s, equilibrium, Jacobian) is timed
// separately. Usage: railcosim_dynamics_bench [CASE.yaml] [simulated seconds, default 1].
// railcosim_dynamics_bench --paper [CASE.yaml]: the case as it is (its train, substeps and whole
// run; default the standalone paper case), the issue 12 speed target cpu/sim < 1.
// Memory (issue 12 item 7): railcosim_dynamics_bench --memory [CASE.yaml] runs the case's 3-car
// train for 2x and then on to 10x the case's steps (t_end_s / dt_s), the calls of a coupled run,
// and prints the resident set size at 2x, 4x, ... 10x; target: 10x and 2x differ by < 1 MB.
// The contact table comes from the start-up cache as in the node (docs/contact.md §3): run with
// RAILCOSIM_CACHE_DIR= (empty) to time its build.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <fstream>

#include <malloc.h>
#include <string>

#include "common/config/CaseDocument.hpp"
#include "dynamics_node/app/MakeDynamicsModel.hpp"
#include "dynamics_node/config/DynamicsCaseReader.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

void run(railcosim::dynamics::config::DynamicsCase dc, std::size_t cars, int substeps,
         double simulated_s,
         const std::shared_ptr<const railcosim::dynamics::vehicle::WheelRailSetup>& wr) {
  using namespace railcosim;
  while (dc.train.cars.size() < cars) {
    auto c = dc.train.cars[1];
    c.name = "middle" + std::to_string(dc.train.cars.size());
    dc.train.cars.insert(dc.train.cars.end() - 1, c);
  }
  dc.train.cars.resize(cars);
  dc.settings.integrator.substeps = substeps;
  const auto t0 = Clock::now();
  dynamics::vehicle::TrainDynamicsModel model(
      dc.train, wr, dynamics::app::makeIrregularity(dc.irregularity), dc.settings);
  const auto t1 = Clock::now();
  const std::clock_t c1 = std::clock();
  const core::LoadSet zero(cars);
  model.setInitialInputs(zero);
  const auto steps = static_cast<std::uint32_t>(simulated_s / dc.dt_s + 0.5);
  double sink = 0.0;
  for (std::uint32_t n = 0; n < steps; ++n) {
    const core::StepInfo step{n, 0, n * dc.dt_s, dc.dt_s};
    model.saveCheckpoint();
    model.restoreCheckpoint();
    model.setInputs(zero);
    model.advance(step);
    sink += model.outputs()[0].acc[2];
    model.acceptStep(step);
  }
  const auto t2 = Clock::now();
  // CPU time of this (single-threaded) process: the figure that does not depend on how busy
  // the machine is.
  const double cpu_s = static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
  const auto& st = model.integratorStats();
  std::printf("%5zu  %8d  %6d  %9.2f  %10.3f  %9.3f  %9.3f  %8.1f  %8.1f  %6ld  %6ld  (%g)\n", cars,
              substeps, model.system().stateSize(), seconds(t0, t1), seconds(t1, t2) / simulated_s,
              cpu_s / simulated_s, seconds(t1, t2) / steps * 1e3,
              static_cast<double>(st.rhsEvaluations) / steps,
              static_cast<double>(st.newtonIterations) / steps, st.factorizations,
              st.convergenceFailures, sink * 0.0);
}

/// Resident set size of this process [bytes] (/proc/self/statm, field 2, in pages).
double residentBytes() {
  std::ifstream statm("/proc/self/statm");
  double size = 0.0, resident = 0.0;
  statm >> size >> resident;
  return resident * 4096.0;
}

/// Bytes the allocator hands out at present (glibc mallinfo2: in-use heap and mmapped blocks).
double heapInUseBytes() {
  const struct mallinfo2 mi = mallinfo2();
  return static_cast<double>(mi.uordblks + mi.hblkhd);
}

int memoryBench(const std::string& path) {
  using namespace railcosim;
  const auto dc =
      dynamics::config::readDynamicsCase(railcosim::config::CaseDocument::fromFile(path));
  auto model = dynamics::app::makeTrainModel(dc);
  const std::size_t cars = dc.train.cars.size();
  const core::LoadSet zero(cars);
  model->setInitialInputs(zero);
  const auto caseSteps = static_cast<std::uint32_t>(std::lround(dc.t_end_s / dc.dt_s));
  std::printf("case steps %u (t_end %.3f s, dt %.4f s), %zu cars\n", caseSteps, dc.t_end_s, dc.dt_s,
              cars);
  std::printf("  steps   x case   RSS [MB]  heap in use [MB]  wall [s]\n");
  double sink = 0.0, rss2 = 0.0, rss10 = 0.0;
  std::uint32_t n = 0;
  const auto t0 = Clock::now();
  for (std::uint32_t factor : {2u, 4u, 6u, 8u, 10u}) {
    for (; n < factor * caseSteps; ++n) {
      const core::StepInfo step{n, 0, n * dc.dt_s, dc.dt_s};
      model->saveCheckpoint();
      model->restoreCheckpoint();
      model->setInputs(zero);
      model->advance(step);
      sink += model->outputs()[0].acc[2];
      model->acceptStep(step);
      sink += model->channelValues()[0];
    }
    const double rss = residentBytes();
    if (factor == 2) rss2 = rss;
    if (factor == 10) rss10 = rss;
    std::printf("%7u  %7u  %9.2f  %16.3f  %8.1f\n", n, factor, rss / 1048576.0,
                heapInUseBytes() / 1048576.0, seconds(t0, Clock::now()));
  }
  const auto summary = model->summary();
  std::printf("RSS(10x) - RSS(2x) = %.3f MB (target < 1 MB)%s  (%g, %zu cars summarised)\n",
              (rss10 - rss2) / 1048576.0, rss10 - rss2 < 1048576.0 ? "" : "  ABOVE TARGET",
              sink * 0.0, summary.size());
  return rss10 - rss2 < 1048576.0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc > 1 && std::string(argv[1]) == "--memory") {
      return memoryBench(argc > 2 ? argv[2]
                                  : std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/base.yaml");
    }
    // --paper [CASE]: the standalone paper case as run (3 cars, whole t_end_s; issue 12 target:
    // faster than real time, cpu/sim < 1).
    const bool paper = argc > 1 && std::string(argv[1]) == "--paper";
    const int a0 = paper ? 2 : 1;
    const std::string path = argc > a0 ? argv[a0]
                                       : std::string(RAILCOSIM_SOURCE_DIR) +
                                             (paper ? "/cases/paper/dynamics_standalone.yaml"
                                                    : "/cases/paper/base.yaml");
    const double simulated = !paper && argc > 2 ? std::atof(argv[2]) : 1.0;
    const auto dc = railcosim::dynamics::config::readDynamicsCase(
        railcosim::config::CaseDocument::fromFile(path));
    const auto t0 = Clock::now();
    // The node's way: from the start-up cache (RAILCOSIM_CACHE_DIR; empty: always built).
    auto wr = railcosim::dynamics::app::makeWheelRail(dc.train.wheelRail);
    std::printf("contact table: %.3f s\n", seconds(t0, Clock::now()));
    std::printf(
        " cars  substeps  states  build [s]  wall/sim [-]  cpu/sim [-]  ms/step  rhs/step  "
        "newton/step  LUs  fails\n");
    if (paper) {  // the case as it is: its train, its substeps, its whole run
      run(dc, dc.train.cars.size(), dc.settings.integrator.substeps, dc.t_end_s, wr);
      return 0;
    }
    for (int sub : {1, 2}) {
      run(dc, 3, sub, simulated, wr);
      run(dc, 8, sub, simulated, wr);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railcosim_dynamics_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
