#include "dynamics_node/app/StandaloneRunner.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>

#include "common/io/OpenCsv.hpp"
#include "dynamics_node/app/MakeDynamicsModel.hpp"

namespace railcosim::dynamics::app {
namespace {

using railcosim::io::openCsv;

/// A write or flush that failed (full disk, I/O error) ends the run naming the file.
void checkWritten(const std::ofstream& out, const std::filesystem::path& path) {
  if (!out) {
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  }
}

}  // namespace

StandaloneResult runStandalone(const config::DynamicsCase& dc, const std::string& outDir) {
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(outDir);
  const std::filesystem::path dir(outDir);
  std::unique_ptr<vehicle::TrainDynamicsModel> model = makeTrainModel(dc);
  const std::size_t nCars = dc.train.cars.size();
  const core::LoadSet zero(nCars);
  model->setInitialInputs(zero);

  const auto catalog = model->channelCatalog();
  const std::size_t perCar = catalog.size() / nCars;
  std::vector<std::ofstream> files;
  for (std::size_t c = 0; c < nCars; ++c) {
    files.push_back(openCsv(dir / (dc.train.cars[c].name + ".csv")));
    files.back() << "time_s";
    for (std::size_t k = 0; k < perCar; ++k) files.back() << ',' << catalog[c * perCar + k].name;
    files.back() << '\n';
  }
  auto writeRow = [&](double t) {
    const std::vector<double> v = model->channelValues();
    for (std::size_t c = 0; c < nCars; ++c) {
      files[c] << t;
      for (std::size_t k = 0; k < perCar; ++k) files[c] << ',' << v[c * perCar + k] + 0.0;
      files[c] << '\n';
      checkWritten(files[c], dir / (dc.train.cars[c].name + ".csv"));
    }
  };
  writeRow(0.0);

  StandaloneResult r;
  const long steps = std::lround(dc.t_end_s / dc.dt_s);
  for (long n = 0; n < steps; ++n) {
    core::StepInfo step;
    step.step = static_cast<std::uint32_t>(n);
    step.t_s = static_cast<double>(n) * dc.dt_s;
    step.dt_s = dc.dt_s;
    model->saveCheckpoint();
    model->setInputs(zero);
    model->advance(step);
    model->acceptStep(step);
    writeRow(step.endTime());
  }
  r.steps = steps;
  r.summary = model->summary();
  std::ofstream sum = openCsv(dir / "summary.csv");
  vehicle::writeSummaryCsv(r.summary, sum);
  sum.flush();
  checkWritten(sum, dir / "summary.csv");
  for (std::size_t c = 0; c < nCars; ++c) {
    files[c].flush();
    checkWritten(files[c], dir / (dc.train.cars[c].name + ".csv"));
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::vector<vehicle::Mode> runModal(const config::DynamicsCase& dc, const std::string& csvPath,
                                    std::ostream& table, double maxPrint_Hz) {
  config::DynamicsCase noTrack = dc;
  noTrack.irregularity.source = config::IrregularitySpec::Source::None;
  std::unique_ptr<vehicle::TrainDynamicsModel> model = makeTrainModel(noTrack);
  std::vector<vehicle::Mode> modes = vehicle::ModalAnalysis::compute(
      model->system(), model->layout(), model->equilibriumJacobian());
  if (!csvPath.empty()) {
    const std::filesystem::path p(csvPath);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    std::ofstream out = openCsv(p);
    out << "mode,frequency_hz,damped_frequency_hz,damping_ratio,car,share,running_gear_share,"
           "description\n";
    for (std::size_t k = 0; k < modes.size(); ++k) {
      out << k << ',' << modes[k].frequency_Hz << ',' << modes[k].dampedFrequency_Hz << ','
          << modes[k].dampingRatio << ',' << modes[k].car << ',' << modes[k].share << ','
          << modes[k].runningGearShare << ",\"" << modes[k].description << "\"\n";
    }
    out.flush();
    checkWritten(out, p);
  }
  table << "  mode   f [Hz]   zeta [-]  share   gear  description (speed "
        << dc.train.speed_mps * 3.6 << " km/h)\n";
  char buf[200];
  for (std::size_t k = 0; k < modes.size(); ++k) {
    if (modes[k].frequency_Hz > maxPrint_Hz) break;
    std::snprintf(buf, sizeof buf, "  %4zu  %7.3f  %8.4f  %4.0f %%  %3.0f %%  %s%s\n", k,
                  modes[k].frequency_Hz, modes[k].dampingRatio, 100.0 * modes[k].share,
                  100.0 * modes[k].runningGearShare, modes[k].description.c_str(),
                  modes[k].dampingRatio < 0.0 ? "  UNSTABLE" : "");
    table << buf;
  }
  // The issue-12 criterion (every mode ζ ≥ 0.05): how many modes miss it, and the worst one.
  std::size_t below = 0, worst = 0;
  for (std::size_t k = 0; k < modes.size(); ++k) {
    if (modes[k].dampingRatio < 0.05) ++below;
    if (modes[k].dampingRatio < modes[worst].dampingRatio) worst = k;
  }
  if (!modes.empty()) {
    std::snprintf(buf, sizeof buf,
                  "  least damped of all %zu modes: %.3f Hz, zeta %.4f, %s; %zu modes below "
                  "zeta 0.05\n",
                  modes.size(), modes[worst].frequency_Hz, modes[worst].dampingRatio,
                  modes[worst].description.c_str(), below);
    table << buf;
  }
  return modes;
}

}  // namespace railcosim::dynamics::app
