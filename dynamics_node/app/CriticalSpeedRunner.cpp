#include "dynamics_node/app/CriticalSpeedRunner.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <stdexcept>

#include "dynamics_node/app/MakeDynamicsModel.hpp"

namespace railcosim::dynamics::app {
namespace {

void validate(const CriticalSpeedSettings& s) {
  if (!(s.startSpeed_kmh > s.endSpeed_kmh && s.endSpeed_kmh > 0.0)) {
    throw std::invalid_argument("critical speed: need start speed > end speed > 0");
  }
  if (!(s.deceleration_m_s2 > 0.0 && s.window_s > 0.0 && s.threshold_mm > 0.0)) {
    throw std::invalid_argument("critical speed: deceleration, window and threshold must be > 0");
  }
}

/// The lateral coordinates whose amplitudes the windows record.
struct LateralCoordinates {
  std::vector<int> wheelsetY, bodyY;
};

LateralCoordinates lateralCoordinates(const vehicle::TrainDynamicsModel& model) {
  const vehicle::MultibodySystem& sys = model.system();
  LateralCoordinates c;
  for (const vehicle::ContactWheelset& w : sys.wheelsets()) {
    c.wheelsetY.push_back(sys.frames()[static_cast<std::size_t>(w.frame)].dof[1]);
  }
  for (const auto& car : model.layout().cars) {
    c.bodyY.push_back(sys.frames()[static_cast<std::size_t>(car.body)].dof[1]);
  }
  return c;
}

/// Advances `steps` coupling steps of dt without loads from step number `step` and time t, and
/// records the largest lateral amplitudes about eq into w.
void runWindow(vehicle::TrainDynamicsModel& model, const LateralCoordinates& lat,
               const Eigen::VectorXd& eq, long steps, double dt, long& step, double& t,
               CriticalSpeedWindow& w) {
  const core::LoadSet zero(model.layout().cars.size());
  for (long k = 0; k < steps; ++k, ++step) {
    core::StepInfo info;
    info.step = static_cast<std::uint32_t>(step);
    info.t_s = t;
    info.dt_s = dt;
    model.setInputs(zero);
    model.advance(info);
    model.acceptStep(info);
    t = info.endTime();
    const Eigen::VectorXd& q = model.state();
    for (int i : lat.wheelsetY) {
      w.wheelsetAmplitude_mm = std::max(w.wheelsetAmplitude_mm, 1e3 * std::fabs(q[i] - eq[i]));
    }
    for (int i : lat.bodyY) {
      w.bodyAmplitude_mm = std::max(w.bodyAmplitude_mm, 1e3 * std::fabs(q[i] - eq[i]));
    }
  }
}

/// After the transient: the last window that still oscillates.
void findCriticalSpeed(const CriticalSpeedSettings& s, CriticalSpeedResult& r) {
  r.criticalSpeed_kmh = s.startSpeed_kmh;
  bool first = true;
  bool any = false;
  for (const CriticalSpeedWindow& w : r.windows) {
    if (w.time_s <= s.transient_s) continue;
    const bool osc = w.wheelsetAmplitude_mm >= s.threshold_mm;
    if (first) r.limitCycleAtStart = osc;
    first = false;
    if (osc) {
      r.criticalSpeed_kmh = w.speed_kmh;
      any = true;
    }
  }
  r.diedOut = !any || r.windows.back().wheelsetAmplitude_mm < s.threshold_mm;
  if (!r.limitCycleAtStart) r.criticalSpeed_kmh = s.startSpeed_kmh;
}

void writeWindows(const std::string& outDir, const CriticalSpeedResult& r) {
  std::filesystem::create_directories(outDir);
  const std::filesystem::path p = std::filesystem::path(outDir) / "critical_speed.csv";
  std::ofstream out(p);
  out << "time_s,speed_kmh,wheelset_amplitude_mm,body_amplitude_mm\n" << std::setprecision(8);
  for (const CriticalSpeedWindow& w : r.windows) {
    out << w.time_s << ',' << w.speed_kmh << ',' << w.wheelsetAmplitude_mm << ','
        << w.bodyAmplitude_mm << '\n';
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

}  // namespace

CriticalSpeedResult runCriticalSpeed(const config::DynamicsCase& dc, const CriticalSpeedSettings& s,
                                     const std::string& outDir, std::ostream* log) {
  validate(s);
  config::DynamicsCase ideal = dc;
  ideal.irregularity.source = config::IrregularitySpec::Source::None;
  ideal.train.speed_mps = s.startSpeed_kmh / 3.6;
  auto model = makeTrainModel(ideal);
  const Eigen::VectorXd eq = model->equilibrium();
  const LateralCoordinates lat = lateralCoordinates(*model);
  Eigen::VectorXd y = eq;
  for (int i : lat.wheelsetY) y[i] += 1e-3 * s.disturbance_mm;
  model->setState(y);

  const double dt = dc.dt_s;
  const long stepsPerWindow = std::max(1L, std::lround(s.window_s / dt));
  CriticalSpeedResult r;
  double t = 0.0, v_kmh = s.startSpeed_kmh;
  long step = 0;
  while (v_kmh > s.endSpeed_kmh) {
    if (step > 0) model->setSpeed(v_kmh / 3.6);
    CriticalSpeedWindow w;
    w.speed_kmh = v_kmh;
    runWindow(*model, lat, eq, stepsPerWindow, dt, step, t, w);
    w.time_s = t;
    r.windows.push_back(w);
    if (log != nullptr) {
      *log << std::fixed << std::setprecision(2) << "  t " << std::setw(7) << t << " s  V "
           << std::setw(6) << v_kmh << " km/h  wheelset " << std::setw(6) << w.wheelsetAmplitude_mm
           << " mm  body " << std::setw(6) << w.bodyAmplitude_mm << " mm\n";
    }
    v_kmh -= 3.6 * s.deceleration_m_s2 * s.window_s;
  }
  findCriticalSpeed(s, r);
  if (!outDir.empty()) writeWindows(outDir, r);
  return r;
}

}  // namespace railcosim::dynamics::app
