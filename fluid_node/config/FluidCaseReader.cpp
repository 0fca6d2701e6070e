#include "fluid_node/config/FluidCaseReader.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <set>
#include <sstream>

#include "common/config/SharedCaseReader.hpp"
#include "fluid_node/core/DefaultCoefficients.hpp"
#include "fluid_node/core/PortalEntryGeometry.hpp"

namespace railcosim::fluid::config {
namespace {

using railcosim::config::Bounds;
using railcosim::config::ConfigNode;

constexpr const char* kNode = "fluid_node";

core::TrainSpec readTrain(const ConfigNode& root, const railcosim::config::TrainSection& shared) {
  using railcosim::config::SharedCaseReader;
  const ConfigNode train = root.child("train");
  const std::string why = "the tunnel flow and loads depend on it";
  core::TrainSpec t;
  t.speed_m_s = SharedCaseReader::require(shared.speed_m_s, train, "speed_m_s", kNode, why);
  t.nose_start_x_m = shared.noseStartX_m;
  t.area_m2 = SharedCaseReader::require(shared.area_m2, train, "area_m2", kNode, why);
  t.perimeter_m = SharedCaseReader::require(shared.perimeter_m, train, "perimeter_m", kNode, why);
  t.nose_length_m =
      SharedCaseReader::require(shared.noseLength_m, train, "nose_length_m", kNode, why);
  t.tail_length_m =
      SharedCaseReader::require(shared.tailLength_m, train, "tail_length_m", kNode, why);
  t.nose_loss_coefficient = SharedCaseReader::require(shared.noseLossCoefficient, train,
                                                      "nose_loss_coefficient", kNode, why);
  t.tail_loss_coefficient = shared.tailLossCoefficient.value_or(t.nose_loss_coefficient);
  t.skin_friction_coefficient = SharedCaseReader::require(shared.skinFrictionCoefficient, train,
                                                          "skin_friction_coefficient", kNode, why);
  const std::vector<ConfigNode> cars = train.childList("cars", 1, 32);
  for (std::size_t k = 0; k < shared.cars.size(); ++k) {
    core::CarSpec c;
    c.name = shared.cars[k].name;
    c.length_m = SharedCaseReader::require(shared.cars[k].length_m, cars[k], "length_m", kNode,
                                           "the train's outline in the tunnel");
    t.cars.push_back(c);
  }
  return t;
}

core::TunnelSpec toTunnel(const railcosim::config::TunnelSection& shared,
                          core::PortalSpec* portal) {
  core::TunnelSpec s;
  s.length_m = shared.length_m;
  s.area_m2 = shared.area_m2;
  s.perimeter_m = shared.perimeter_m;
  s.roughness_m = shared.roughness_m;
  portal->entry_loss_coefficient = shared.portal.entryLossCoefficient;
  portal->end_correction_factor = shared.portal.endCorrectionFactor;
  portal->radiation = shared.portal.radiation;
  return s;
}

void checkName(const ConfigNode& node, const std::string& name, std::set<std::string>* seen) {
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) {
      node.fail("name", "'" + name + "' may contain only letters, digits, '_' and '-'");
    }
  }
  if (!seen->insert(name).second) node.fail("name", "duplicate probe name '" + name + "'");
}

/// `fluid.airshafts`: side branches of the tunnel to the open air (docs/fluid.md §1).
void readAirshafts(const ConfigNode& fluid, core::FluidSpec* spec) {
  if (!fluid.has("airshafts")) return;
  const double length = spec->tunnel.length_m;
  for (const ConfigNode& a : fluid.childList("airshafts", 0, 100)) {
    core::AirshaftSpec s;
    s.x_m = a.getDouble("x_m", Bounds::between(0.0, length));
    s.area_m2 = a.getDouble("area_m2", Bounds::aboveUpTo(0.0, spec->tunnel.area_m2));
    s.perimeter_m = a.getDouble("perimeter_m", Bounds::aboveUpTo(0.0, 500.0));
    s.length_m = a.getDouble("length_m", Bounds::between(0.5, 2000.0));
    const double dh = 4.0 * s.area_m2 / s.perimeter_m;
    s.roughness_m = a.getDouble("roughness_m", Bounds::between(0.0, 0.1 * dh));
    s.loss_out = a.getDouble("loss_out", Bounds::between(0.0, 20.0), s.loss_out);
    s.loss_in = a.getDouble("loss_in", Bounds::between(0.0, 20.0), s.loss_in);
    s.end_correction_factor =
        a.getDouble("end_correction_factor", Bounds::between(0.0, 4.0), s.end_correction_factor);
    const double radius = std::sqrt(s.area_m2 / 3.14159265358979323846);
    if (s.x_m - radius < 0.0 || s.x_m + radius > length) {
      a.fail("x_m", "value " + std::to_string(s.x_m) + ": the opening (radius " +
                        std::to_string(radius) + " m) must lie inside the tunnel [0, " +
                        std::to_string(length) + "] m");
    }
    if (!spec->airshafts.empty()) {
      const core::AirshaftSpec& prev = spec->airshafts.back();
      if (s.x_m - radius < prev.x_m + std::sqrt(prev.area_m2 / 3.14159265358979323846)) {
        a.fail("x_m", "value " + std::to_string(s.x_m) +
                          ": airshafts must be listed by increasing x_m and their openings "
                          "must not overlap");
      }
    }
    a.finish();
    spec->airshafts.push_back(s);
  }
}

void readProbes(const ConfigNode& fluid, core::FluidSpec* spec, bool tunnel) {
  const auto probes = fluid.optionalChild("probes");
  if (!probes) return;
  std::set<std::string> seen;
  if (probes->has("tunnel")) {
    for (const ConfigNode& p : probes->childList("tunnel", 0, 1000)) {
      core::TunnelProbeSpec s;
      s.name = p.getString("name");
      checkName(p, s.name, &seen);
      const double l = tunnel ? spec->tunnel.length_m : 1e5;
      s.x_m = p.getDouble("x_m", Bounds::between(0.0, l));
      p.finish();
      spec->tunnel_probes.push_back(s);
    }
  }
  if (probes->has("train")) {
    for (const ConfigNode& p : probes->childList("train", 0, 1000)) {
      core::TrainProbeSpec s;
      s.name = p.getString("name");
      checkName(p, s.name, &seen);
      const auto nCars = static_cast<std::int64_t>(spec->train.cars.size());
      s.car = static_cast<std::size_t>(p.getInt("car", 0, nCars - 1));
      s.x_m = p.getDouble("x_m", Bounds::between(0.0, spec->train.cars[s.car].length_m));
      s.stagnation_cp = p.getDouble("stagnation_cp", Bounds::between(-2.0, 1.0), 0.0);
      p.finish();
      spec->train_probes.push_back(s);
    }
  }
  if (probes->has("shaft")) {
    for (const ConfigNode& p : probes->childList("shaft", 0, 1000)) {
      core::ShaftProbeSpec s;
      s.name = p.getString("name");
      checkName(p, s.name, &seen);
      if (spec->airshafts.empty()) {
        p.fail("shaft", "a shaft probe needs fluid.airshafts (there are none)");
      }
      const auto nShafts = static_cast<std::int64_t>(spec->airshafts.size());
      s.shaft = static_cast<std::size_t>(p.getInt("shaft", 0, nShafts - 1));
      s.depth_m = p.getDouble("depth_m", Bounds::between(0.0, spec->airshafts[s.shaft].length_m));
      p.finish();
      spec->shaft_probes.push_back(s);
    }
  }
  probes->finish();
}

core::CarAeroCoefficients readCoefficients(const ConfigNode& n, core::CarAeroCoefficients c) {
  const Bounds coeff = Bounds::between(-5.0, 5.0);
  c.drag_open = n.getDouble("drag_open", Bounds::between(0.0, 5.0), c.drag_open);
  c.lift_open = n.getDouble("lift_open", coeff, c.lift_open);
  c.lift_tunnel = n.getDouble("lift_tunnel", coeff, c.lift_tunnel);
  c.side_open = n.getDouble("side_open", coeff, c.side_open);
  c.side_tunnel = n.getDouble("side_tunnel", coeff, c.side_tunnel);
  c.lift_slope_per_rad =
      n.getDouble("lift_slope_per_rad", Bounds::between(-20, 20), c.lift_slope_per_rad);
  c.side_slope_per_rad =
      n.getDouble("side_slope_per_rad", Bounds::between(-20, 20), c.side_slope_per_rad);
  c.lift_per_heave_per_m =
      n.getDouble("lift_per_heave_per_m", Bounds::between(-100, 100), c.lift_per_heave_per_m);
  c.side_per_offset_per_m =
      n.getDouble("side_per_offset_per_m", Bounds::between(-100, 100), c.side_per_offset_per_m);
  c.pressure_centre_x_m =
      n.getDouble("pressure_centre_x_m", Bounds::between(-50, 50), c.pressure_centre_x_m);
  c.pressure_centre_z_m =
      n.getDouble("pressure_centre_z_m", Bounds::between(-5, 5), c.pressure_centre_z_m);
  c.drag_height_m = n.getDouble("drag_height_m", Bounds::between(-5, 5), c.drag_height_m);
  n.finish();
  return c;
}

void readLoads(const ConfigNode& fluid, core::FluidSpec* spec) {
  const std::size_t n = spec->train.cars.size();
  for (std::size_t k = 0; k < n; ++k) spec->loads.cars.push_back(core::defaultCoefficients(k, n));
  const auto loads = fluid.optionalChild("loads");
  if (!loads) return;
  spec->loads.admittance_time_constant_s =
      loads->getDouble("admittance_time_constant_s", Bounds::between(0.0, 10.0),
                       spec->loads.admittance_time_constant_s);
  if (loads->has("cars")) {
    const std::vector<ConfigNode> cars = loads->childList("cars", n, n);
    for (std::size_t k = 0; k < n; ++k) {
      // Optional 'name' must match train.cars[k].name, so a reordered list is caught.
      if (cars[k].has("name") && cars[k].getString("name") != spec->train.cars[k].name) {
        cars[k].fail("name", "'" + cars[k].getString("name") + "' does not match train.cars[" +
                                 std::to_string(k) + "].name '" + spec->train.cars[k].name + "'");
      }
      spec->loads.cars[k] = readCoefficients(cars[k], spec->loads.cars[k]);
    }
  }
  if (const auto b = loads->optionalChild("buffeting")) {
    core::BuffetingSpec& s = spec->loads.buffeting;
    s.enabled = b->getBool("enabled");
    s.seed = static_cast<std::uint64_t>(b->getInt("seed", 0, INT64_MAX, 1));
    s.lift_rms = b->getDouble("lift_rms", Bounds::between(0.0, 1.0), s.lift_rms);
    s.side_rms = b->getDouble("side_rms", Bounds::between(0.0, 1.0), s.side_rms);
    s.strouhal = b->getDouble("strouhal", Bounds::aboveUpTo(0.0, 2.0), s.strouhal);
    s.height_m = b->getDouble("height_m", Bounds::aboveUpTo(0.0, 10.0), s.height_m);
    b->finish();
  }
  loads->finish();
}

/// `fluid.model`: the environment fluid_node solves (openfoam belongs to openfoam_fluid_node).
core::EnvironmentKind readModel(const ConfigNode& fluid) {
  const std::string model = fluid.getEnum("model", {"tunnel1d", "open_air", "openfoam"});
  if (model == "openfoam") {
    fluid.fail("model",
               "'openfoam' is the model of openfoam_fluid_node, not of fluid_node "
               "(run_case.sh picks it without launch.fluid; docs/openfoam.md)");
  }
  return model == "tunnel1d" ? core::EnvironmentKind::Tunnel1d : core::EnvironmentKind::OpenAir;
}

void readAtmosphere(const ConfigNode& atm, core::FluidSpec* spec) {
  spec->atmosphere.pressure_pa =
      atm.getDouble("pressure_pa", Bounds::between(5e4, 1.2e5), spec->atmosphere.pressure_pa);
  spec->atmosphere.temperature_k =
      atm.getDouble("temperature_k", Bounds::between(220.0, 330.0), spec->atmosphere.temperature_k);
  atm.finish();
}

/// Cell size (tunnel only), CFL number, limiter and time integrator.
void readNumerics(const ConfigNode& fluid, core::FluidSpec* spec, bool tunnel) {
  if (tunnel) {
    spec->numerics.cell_size_m =
        fluid.getDouble("cell_size_m", Bounds::between(0.05, spec->tunnel.length_m / 8.0));
  } else {
    fluid.ignore({"cell_size_m"});
  }
  spec->numerics.cfl = fluid.getDouble("cfl", Bounds::aboveUpTo(0.0, 1.0), spec->numerics.cfl);
  const std::string limiter =
      fluid.getEnum("limiter", {"minmod", "van_leer", "monotonized_central"}, "van_leer");
  spec->numerics.limiter = limiter == "minmod"     ? core::Limiter::Minmod
                           : limiter == "van_leer" ? core::Limiter::VanLeer
                                                   : core::Limiter::MonotonizedCentral;
  const std::string rk = fluid.getEnum("time_integrator", {"ssp_rk2", "ssp_rk3"}, "ssp_rk3");
  spec->numerics.integrator =
      rk == "ssp_rk2" ? core::TimeIntegrator::SspRk2 : core::TimeIntegrator::SspRk3;
}

/// `fluid.portal_entry`; Howe's model needs the nose to start where the entry is not yet felt.
void readPortalEntry(const ConfigNode& fluid, core::FluidSpec* spec, bool tunnel) {
  const std::string entry = fluid.getEnum("portal_entry", {"howe", "none"}, "howe");
  spec->portal_entry =
      entry == "none" ? core::PortalEntryModel::None : core::PortalEntryModel::Howe;
  if (tunnel && spec->portal_entry == core::PortalEntryModel::Howe) {
    const double lead = core::PortalEntryGeometry::lead_m(spec->tunnel.area_m2);
    if (spec->train.nose_start_x_m > -lead) {
      std::ostringstream os;
      os << "howe (the default) needs the nose to start at least " << std::fixed
         << std::setprecision(1) << lead << " m (6 tunnel radii) before the portal, where the 3D "
         << "entry is first felt; train.nose_start_x_m is " << spec->train.nose_start_x_m
         << ": start the nose further out or set fluid.portal_entry: none";
      fluid.fail("portal_entry", os.str());
    }
  }
}

void readWallFriction(const ConfigNode& wf, core::FluidSpec* spec) {
  const std::string unsteady = wf.getEnum("unsteady", {"vardy_brown", "none"}, "vardy_brown");
  spec->wall_friction.unsteady = unsteady == "none" ? core::UnsteadyFrictionModel::None
                                                    : core::UnsteadyFrictionModel::VardyBrown;
  spec->wall_friction.reynolds_number =
      wf.getDouble("reynolds_number", Bounds::between(1e4, 1e9), 0.0);
  wf.finish();
}

}  // namespace

FluidCase readFluidCase(const railcosim::config::CaseDocument& doc) {
  const ConfigNode root = doc.root();
  const railcosim::config::SharedCase shared = railcosim::config::SharedCaseReader::read(doc);
  FluidCase fc;
  fc.t_end_s = shared.run.t_end_s;
  fc.dt_s = shared.run.dt_s;

  core::FluidSpec& spec = fc.spec;
  const ConfigNode fluid = root.child("fluid");
  spec.train = readTrain(root, shared.train);
  spec.environment = readModel(fluid);
  const bool tunnel = spec.environment == core::EnvironmentKind::Tunnel1d;
  if (tunnel && !shared.tunnel) {
    root.fail("tunnel",
              "missing required key 'tunnel' (fluid_node needs it for fluid.model "
              "tunnel1d: the tunnel's length, area, perimeter and roughness)");
  }
  if (shared.tunnel) spec.tunnel = toTunnel(*shared.tunnel, &spec.portal);

  if (const auto atm = fluid.optionalChild("atmosphere")) readAtmosphere(*atm, &spec);
  readNumerics(fluid, &spec, tunnel);
  readPortalEntry(fluid, &spec, tunnel);
  if (const auto wf = fluid.optionalChild("wall_friction")) readWallFriction(*wf, &spec);
  if (tunnel) {
    readAirshafts(fluid, &spec);
  } else if (fluid.has("airshafts")) {
    fluid.fail("airshafts",
               "airshafts are side branches of the tunnel; this case has no 'tunnel' "
               "section (fluid.model: open_air), so remove fluid.airshafts");
  }
  readProbes(fluid, &spec, tunnel);
  readLoads(fluid, &spec);
  if (const auto wd = fluid.optionalChild("wave_diagram")) {
    fc.wave_diagram.interval_s =
        wd->getDouble("interval_s", Bounds::aboveUpTo(0.0, 10.0), fc.wave_diagram.interval_s);
    fc.wave_diagram.spacing_m =
        wd->getDouble("spacing_m", Bounds::aboveUpTo(0.0, 1000.0), fc.wave_diagram.spacing_m);
    wd->finish();
  }
  fluid.finish();
  return fc;
}

}  // namespace railcosim::fluid::config
