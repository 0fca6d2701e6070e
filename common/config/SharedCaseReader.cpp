#include "common/config/SharedCaseReader.hpp"

#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include "common/config/CaseSchema.hpp"

namespace railcosim::config {
namespace {

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

RunSection readRun(const ConfigNode& root) {
  const ConfigNode run = *root.section("run");
  RunSection r;
  r.t_end_s = run.number("t_end_s");
  r.dt_s = run.number("dt_s");
  if (r.dt_s > r.t_end_s) run.fail("dt_s", "must not exceed run.t_end_s");
  const double steps = r.t_end_s / r.dt_s;
  if (steps > 1.0e8) run.fail("dt_s", "more than 1e8 steps; choose a larger run.dt_s");
  if (std::abs(steps - std::round(steps)) > 1e-6 * steps) {
    run.fail("dt_s", "run.t_end_s must be a whole multiple of run.dt_s");
  }
  r.steps = static_cast<unsigned long>(std::llround(steps));
  r.progressInterval_s = run.number("progress_interval_s");
  if (const auto t = run.section("timeouts")) {
    r.startupTimeout_s = t->number("startup_s");
    r.sampleTimeout_s = t->number("sample_s");
    r.peerTimeout_s = t->number("peer_s");
    t->finish();
  }
  run.finish();
  return r;
}

TrainSection readTrain(const ConfigNode& root) {
  const ConfigNode train = *root.section("train");
  TrainSection t;
  t.speed_m_s = train.optionalNumber("speed_m_s");
  t.noseStartX_m = train.number("nose_start_x_m");
  t.area_m2 = train.optionalNumber("area_m2");
  t.perimeter_m = train.optionalNumber("perimeter_m");
  t.noseLength_m = train.optionalNumber("nose_length_m");
  t.tailLength_m = train.optionalNumber("tail_length_m");
  t.noseLossCoefficient = train.optionalNumber("nose_loss_coefficient");
  t.tailLossCoefficient = train.optionalNumber("tail_loss_coefficient");
  if (!t.tailLossCoefficient) t.tailLossCoefficient = t.noseLossCoefficient;
  t.skinFrictionCoefficient = train.optionalNumber("skin_friction_coefficient");
  std::set<std::string> seen;
  for (const ConfigNode& car : train.list("cars")) {
    CarSection c;
    c.name = car.text("name");
    for (char ch : c.name) {
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) {
        car.fail("name", quoted(c.name) + " may contain only letters, digits, '_' and '-'");
      }
    }
    if (c.name.size() > 64) car.fail("name", "longer than 64 characters");
    if (!seen.insert(c.name).second) car.fail("name", "duplicate car name " + quoted(c.name));
    c.length_m = car.optionalNumber("length_m");
    car.finish();
    t.cars.push_back(std::move(c));
  }
  const auto& head = t.cars.front().length_m;
  const auto& tail = t.cars.back().length_m;
  if (t.noseLength_m && head && *t.noseLength_m > *head) {
    train.fail("nose_length_m", "value " + num(*t.noseLength_m) + " is longer than the head car (" +
                                    num(*head) + " m); allowed: up to that");
  }
  if (t.tailLength_m && tail && *t.tailLength_m > *tail) {
    train.fail("tail_length_m", "value " + num(*t.tailLength_m) + " is longer than the tail car (" +
                                    num(*tail) + " m); allowed: up to that");
  }
  if (t.noseLength_m && t.tailLength_m && t.length_m() > 0.0 &&
      *t.noseLength_m + *t.tailLength_m > t.length_m()) {
    train.fail("tail_length_m", "nose and tail together (" +
                                    num(*t.noseLength_m + *t.tailLength_m) +
                                    " m) exceed the train length " + num(t.length_m()) + " m");
  }
  train.finish();
  return t;
}

TunnelSection readTunnel(const ConfigNode& tunnel, const TrainSection& train) {
  TunnelSection s;
  s.length_m = tunnel.number("length_m");
  s.area_m2 = tunnel.number("area_m2");
  s.perimeter_m = tunnel.number("perimeter_m");
  s.roughness_m = tunnel.number("roughness_m");
  if (train.area_m2 && *train.area_m2 >= 0.6 * s.area_m2) {
    tunnel.fail("area_m2", "value " + num(s.area_m2) + " gives a blockage ratio train/tunnel of " +
                               num(*train.area_m2 / s.area_m2) +
                               "; allowed: tunnel area > train.area_m2 / 0.6");
  }
  const double hydraulicDiameter = 4.0 * s.area_m2 / s.perimeter_m;
  if (s.roughness_m >= 0.1 * hydraulicDiameter) {
    tunnel.fail("roughness_m", "value " + num(s.roughness_m) +
                                   " is not small against the hydraulic diameter " +
                                   num(hydraulicDiameter) + " m; allowed: < D_h / 10");
  }
  if (const auto p = tunnel.section("portal")) {
    s.portal.entryLossCoefficient = p->number("entry_loss_coefficient");
    s.portal.endCorrectionFactor = p->number("end_correction_factor");
    s.portal.radiation = p->boolean("radiation");
    p->finish();
  }
  tunnel.finish();
  return s;
}

ToleranceSection readTolerance(const ConfigNode& c, const std::string& key, double fallback) {
  ToleranceSection t;
  t.relative = fallback;
  if (const auto n = c.section(key)) {
    t.relative = n->optionalNumber("relative").value_or(fallback);
    t.absolute = n->number("absolute");
    n->finish();
  }
  return t;
}

CouplingSection readCoupling(const ConfigNode& c, const RunSection& run) {
  CouplingSection s;
  s.mode = c.choice("mode");
  s.scheme = c.choice("scheme");
  s.acceleration = c.choice("acceleration");
  s.relaxation = c.number("relaxation");
  if (const auto q = c.section("iqn_ils")) {
    s.iqnMaxColumns = static_cast<int>(q->integer("max_columns"));
    s.iqnReuseSteps = static_cast<int>(q->integer("reuse_steps"));
    s.iqnFilterEpsilon = q->number("filter_epsilon");
    q->finish();
  }
  const double tolerance = c.number("tolerance");
  s.maxIterations = static_cast<int>(c.integer("max_iterations"));
  s.minIterations = static_cast<int>(c.integer("min_iterations"));
  if (s.minIterations > s.maxIterations) {
    c.fail("min_iterations",
           "must not exceed coupling.max_iterations (" + std::to_string(s.maxIterations) + ")");
  }
  // Used by implicit serial coupling only; with another mode or scheme the coupler logs that it
  // is not used (a case that sets it stays valid when a run switches the mode with --set).
  s.acceptOnLoads = c.boolean("accept_on_loads");
  s.kinematics = readTolerance(c, "kinematics_tolerance", tolerance);
  s.loads = readTolerance(c, "loads_tolerance", tolerance);
  s.predictor = c.choice("predictor");
  if (const auto d = c.section("divergence")) {
    s.divergenceGrowthFactor = d->number("growth_factor");
    s.divergenceGrowthIterations = static_cast<int>(d->integer("growth_iterations"));
    d->finish();
  }
  if (const auto k = c.section("checkpoint")) {
    const auto steps = k->integer("interval_steps");
    const double seconds = k->number("interval_s");
    s.checkpointKeep = static_cast<int>(k->integer("keep"));
    if (steps > 0 && seconds > 0.0) {
      k->fail("interval_s",
              "set either coupling.checkpoint.interval_steps or interval_s, not both");
    }
    s.checkpointEverySteps = static_cast<unsigned long>(steps);
    if (seconds > 0.0 && run.dt_s > 0.0) {
      const double n = std::round(seconds / run.dt_s);
      if (n < 1.0 || std::fabs(n * run.dt_s - seconds) > 1e-9 * seconds) {
        k->fail("interval_s", std::to_string(seconds) + " s is not a whole multiple of run.dt_s (" +
                                  std::to_string(run.dt_s) + " s)");
      }
      s.checkpointEverySteps = static_cast<unsigned long>(n);
    }
    k->finish();
  }
  c.finish();
  return s;
}

}  // namespace

std::vector<std::string> TrainSection::bodyNames() const {
  std::vector<std::string> names;
  for (const auto& c : cars) names.push_back(c.name);
  return names;
}

double TrainSection::length_m() const {
  double l = 0.0;
  for (const auto& c : cars) l += c.length_m.value_or(0.0);
  return l;
}

SharedCase SharedCaseReader::read(const CaseDocument& document) {
  return read(document.root(), document.sourceName());
}

SharedCase SharedCaseReader::read(const ConfigNode& root, const std::string& source) {
  SharedCase s;
  s.source = source;
  s.run = readRun(root);
  s.train = readTrain(root);
  if (const auto t = root.section("tunnel")) s.tunnel = readTunnel(*t, s.train);
  if (const auto c = root.section("coupling")) s.coupling = readCoupling(*c, s.run);
  if (const auto l = root.section("launch")) {
    s.launch.fluid = l->text("fluid");
    s.launch.dynamics = l->text("dynamics");
    l->finish();
  }
  if (root.has("nodes")) {
    // Third-party nodes own what is inside nodes.<name>; the shape is shared.
    const ConfigNode nodes = root.child("nodes");
    for (const auto& [name, isMapping] : nodes.entries()) {
      if (!isMapping) nodes.fail(name, "expected a mapping of that node's keys");
      if (name.size() > 64) nodes.fail(name, "node name longer than 64 characters");
    }
  }
  for (const auto& section : CaseSchema::sections()) root.ignore({section});
  root.finish();
  return s;
}

double SharedCaseReader::require(const std::optional<double>& value, const ConfigNode& section,
                                 const std::string& key, const std::string& node,
                                 const std::string& why) {
  if (!value) {
    section.fail(key,
                 "missing required key " + quoted(key) + " (" + node + " needs it: " + why + ")");
  }
  return *value;
}

}  // namespace railcosim::config
