#include "fluid_node/app/StandaloneRunner.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "common/io/OpenCsv.hpp"
#include "fluid_node/app/MakeFluidModel.hpp"

namespace railcosim::fluid::app {
namespace {

using railcosim::io::openCsv;

void writeLoads(std::ofstream& out, double t, const railcosim::core::LoadSet& loads) {
  out << t;
  for (const auto& l : loads) {
    for (int i = 0; i < 3; ++i) out << ',' << l.force[i] + 0.0;  // + 0.0: no "-0"
    for (int i = 0; i < 3; ++i) out << ',' << l.moment[i] + 0.0;
  }
  out << '\n';
}

void writeRow(std::ofstream& out, double t, const std::vector<double>& values) {
  out << t;
  for (double v : values) out << ',' << v + 0.0;
  out << '\n';
}

}  // namespace

StandaloneResult runStandalone(const config::FluidCase& fc, const std::string& outDir) {
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(outDir);
  const std::filesystem::path dir(outDir);
  std::unique_ptr<core::TunnelFluidModel> model = makeTunnelFluidModel(fc);
  const core::FluidSpec& spec = fc.spec;

  std::ofstream probes = openCsv(dir / "probes.csv");
  probes << "time_s";
  for (const auto& name : model->probeNames()) probes << ',' << name;
  probes << '\n';
  std::ofstream loads = openCsv(dir / "loads.csv");
  loads << "time_s";
  for (const auto& car : spec.train.cars) {
    for (const char* k : {"_fx_n", "_fy_n", "_fz_n", "_mx_nm", "_my_nm", "_mz_nm"}) {
      loads << ',' << car.name << k;
    }
  }
  loads << '\n';
  std::ofstream path = openCsv(dir / "train_path.csv");
  path << "time_s,nose_x_m,tail_x_m\n";
  std::ofstream xt = openCsv(dir / "pressure_xt.csv");
  const core::TunnelFlowSolver* flow = model->flow();
  std::vector<double> xs;
  if (flow) {
    const auto stride = static_cast<std::size_t>(
        std::max(1.0, std::round(fc.wave_diagram.spacing_m / flow->cellSize_m())));
    for (std::size_t i = stride / 2; i < flow->cellCount(); i += stride) {
      xs.push_back(flow->cellCentre_m(i));
    }
  }
  xt << "time_s";
  for (double x : xs) xt << ',' << x;
  xt << '\n';

  const double trainLength = spec.train.length_m();
  double nextXt = 0.0;
  auto record = [&](double t) {
    writeRow(probes, t, model->probePressures_pa());
    writeLoads(loads, t, model->outputs());
    const double nose = model->noseX_m();
    path << t << ',' << nose << ',' << nose - trainLength << '\n';
    if (flow && t + 1e-9 >= nextXt) {
      std::vector<double> row;
      row.reserve(xs.size());
      for (double x : xs) row.push_back(flow->gaugePressureAt(x));
      writeRow(xt, t, row);
      nextXt += fc.wave_diagram.interval_s;
    }
  };

  record(0.0);
  const railcosim::core::KinematicsSet nominal(spec.train.cars.size());  // no car-body motion
  const auto steps = static_cast<std::size_t>(std::llround(fc.t_end_s / fc.dt_s));
  for (std::size_t n = 0; n < steps; ++n) {
    const railcosim::core::StepInfo step{static_cast<std::uint32_t>(n), 0,
                                         static_cast<double>(n) * fc.dt_s, fc.dt_s};
    model->saveCheckpoint();
    model->restoreCheckpoint();
    model->setInputs(nominal);
    model->advance(step);
    model->acceptStep(step);
    record(step.endTime());
  }
  model->finish(false);
  for (std::ofstream* f : {&probes, &loads, &path, &xt}) {
    f->flush();
    if (!*f) throw std::runtime_error("writing the standalone results in " + outDir + " failed");
  }
  StandaloneResult r;
  r.steps = steps;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace railcosim::fluid::app
