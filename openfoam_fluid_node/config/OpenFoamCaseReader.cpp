#include "openfoam_fluid_node/config/OpenFoamCaseReader.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>
#include <string>

#include "common/config/ConfigError.hpp"
#include "common/config/SharedCaseReader.hpp"

namespace railcosim::openfoam::config {
namespace {

using railcosim::config::Bounds;
using railcosim::config::ConfigNode;

constexpr const char* kNode = "openfoam_fluid_node";
/// Upper bound of the generated mesh: beyond it the case is a cluster case in 3D, not a 2D one.
constexpr std::int64_t kMaxCells = 20'000'000;

std::string metres(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g m", v);
  return buf;
}

void readTrain(const ConfigNode& root, const railcosim::config::SharedCase& shared,
               OpenFoamCase* c) {
  using railcosim::config::SharedCaseReader;
  const ConfigNode train = root.child("train");
  const std::string why = "the generated mesh and its motion depend on it";
  c->speed_m_s = SharedCaseReader::require(shared.train.speed_m_s, train, "speed_m_s", kNode, why);
  const double area = SharedCaseReader::require(shared.train.area_m2, train, "area_m2", kNode,
                                                "the 2D section's blockage is the train's");
  const std::vector<ConfigNode> cars = train.childList("cars", 1, 32);
  double front = shared.train.noseStartX_m;
  const std::size_t n = shared.train.cars.size();
  for (std::size_t k = 0; k < n; ++k) {
    CarOutline car;
    car.name = shared.train.cars[k].name;
    const double length = SharedCaseReader::require(shared.train.cars[k].length_m, cars[k],
                                                    "length_m", kNode, "the car's mesh");
    car.slot_front_x_m = front;
    car.slot_rear_x_m = front - length;
    car.cg_x_m = front - 0.5 * length;
    front -= length;
    c->cars.push_back(car);
  }
  if (!shared.tunnel) {
    root.fail("tunnel",
              "missing required key 'tunnel' (openfoam_fluid_node meshes the tunnel: its "
              "length and area)");
  }
  c->tunnel_length_m = shared.tunnel->length_m;
  c->blockage = area / shared.tunnel->area_m2;
  c->span_m = area;  // divided by car_height_m once that is read
}

void readProbes(const ConfigNode& fluid, OpenFoamCase* c) {
  const auto probes = fluid.optionalChild("probes");
  if (!probes) return;
  std::set<std::string> seen;
  for (const ConfigNode& p : probes->childList("tunnel", 0, 1000)) {
    ProbePoint s;
    s.name = p.getString("name");
    for (char ch : s.name) {
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) {
        p.fail("name", "'" + s.name + "' may contain only letters, digits, '_' and '-'");
      }
    }
    if (!seen.insert(s.name).second) p.fail("name", "duplicate probe name '" + s.name + "'");
    s.x_m = p.getDouble("x_m", Bounds::between(0.0, c->tunnel_length_m));
    // A wall probe: the centre of the background cell under the tunnel roof, which no car's
    // component mesh reaches (checked below), so it is never an interpolated or hole cell.
    s.z_m = c->tunnel_height_m - 0.5 * c->cell_size_m;
    p.finish();
    c->probes.push_back(s);
  }
  // Probes on the train (fluid_node's train probes) are not placed yet (docs/openfoam.md): an
  // empty list is accepted, a probe would be silently missing from the results, so it is refused.
  if (!probes->childList("train", 0, 1000).empty()) {
    probes->fail("train",
                 "probes on the moving cars are not placed by the OpenFOAM node yet "
                 "(docs/openfoam.md); set fluid.probes.train: [] or use fluid.probes.tunnel");
  }
  probes->finish();
}

/// The component mesh around a car: overset margin, ground clearance, room under the roof.
void checkCarMesh(const ConfigNode& of, const OpenFoamCase* c) {
  const double h = std::max(c->cell_size_m, c->car_cell_size_m);
  if (c->overset_margin_m < 3.0 * c->car_cell_size_m) {
    of.fail("overset_margin_m", metres(c->overset_margin_m) +
                                    " is unmeshable: the component "
                                    "mesh around each car needs at least 3 car cells (" +
                                    metres(3.0 * c->car_cell_size_m) +
                                    ") for the overset interpolation");
  }
  if (c->ground_clearance_m < 4.0 * h) {
    of.fail("ground_clearance_m", metres(c->ground_clearance_m) +
                                      " is unmeshable: the gap under the car must hold 2 "
                                      "background and 2 car cells, at least " +
                                      metres(4.0 * h) +
                                      " (or make cell_size_m / car_cell_size_m smaller)");
  }
  const double componentTop = c->ground_clearance_m + c->car_height_m + c->overset_margin_m;
  if (componentTop > c->tunnel_height_m - 2.0 * c->cell_size_m) {
    of.fail("car_height_m", metres(c->car_height_m) +
                                " is unmeshable: with the clearance and the overset margin "
                                "the car's mesh reaches z = " +
                                metres(componentTop) + ", but the 2D tunnel is " +
                                metres(c->tunnel_height_m) + " high (car_height_m / blockage " +
                                std::to_string(c->blockage) +
                                ") and 2 background cells must stay under the roof");
  }
}

/// Car bodies in their slots, the gaps between them taken half from each neighbour.
void placeCarBodies(const ConfigNode& of, OpenFoamCase* c) {
  const std::size_t n = c->cars.size();
  if (n > 1 && c->car_gap_m < 2.0 * c->overset_margin_m + 2.0 * c->cell_size_m) {
    of.fail("car_gap_m",
            metres(c->car_gap_m) +
                " is unmeshable: the component meshes of two cars must not "
                "overlap, so the gap must be at least 2 overset margins + 2 background cells (" +
                metres(2.0 * c->overset_margin_m + 2.0 * c->cell_size_m) + ")");
  }
  for (std::size_t k = 0; k < n; ++k) {
    CarOutline& car = c->cars[k];
    car.body_front_x_m = car.slot_front_x_m - (k > 0 ? 0.5 * c->car_gap_m : 0.0);
    car.body_rear_x_m = car.slot_rear_x_m + (k + 1 < n ? 0.5 * c->car_gap_m : 0.0);
    if (car.body_front_x_m - car.body_rear_x_m < 4.0 * c->car_cell_size_m) {
      of.fail("car_gap_m", "unmeshable: car '" + car.name +
                               "' is shorter than 4 car cells "
                               "once the gaps are taken from it");
    }
  }
}

/// The train's meshes stay inside the domain for the whole run, the open air above the roof.
void checkDomain(const ConfigNode& of, const railcosim::config::SharedCase& shared,
                 const OpenFoamCase* c) {
  const double tail0 = c->cars.back().body_rear_x_m - c->overset_margin_m;
  const double noseEnd =
      c->cars.front().body_front_x_m + c->overset_margin_m + c->speed_m_s * shared.run.t_end_s;
  const double last = c->tunnel_length_m + c->open_air_length_m - 2.0 * c->cell_size_m;
  if (tail0 < -c->open_air_length_m + 2.0 * c->cell_size_m || noseEnd > last) {
    of.fail("open_air_length_m",
            metres(c->open_air_length_m) + " is unmeshable: the train's meshes span x = " +
                metres(tail0) + " at t = 0 and reach x = " + metres(noseEnd) +
                " at run.t_end_s; the domain is x = -open_air_length_m .. tunnel.length_m + "
                "open_air_length_m (tunnel portals at 0 and " +
                metres(c->tunnel_length_m) + "), with 2 background cells to spare");
  }
  if (c->open_air_height_m < c->tunnel_height_m + 2.0 * c->cell_size_m) {
    of.fail("open_air_height_m", metres(c->open_air_height_m) +
                                     " is unmeshable: the open air "
                                     "must reach above the tunnel roof (" +
                                     metres(c->tunnel_height_m) +
                                     ") by 2 background cells at least");
  }
}

/// Background and car cell counts, at most kMaxCells together.
void countCells(const ConfigNode& of, OpenFoamCase* c) {
  const double lx = c->tunnel_length_m + 2.0 * c->open_air_length_m;
  c->background_cells =
      cellsAlong(lx, c->cell_size_m) * cellsAlong(c->tunnel_height_m, c->cell_size_m);
  c->background_cells += 2 * cellsAlong(c->open_air_length_m, c->cell_size_m) *
                         cellsAlong(c->open_air_height_m - c->tunnel_height_m, c->cell_size_m);
  c->car_cells = 0;
  for (const CarOutline& car : c->cars) {
    const double bx = car.body_front_x_m - car.body_rear_x_m;
    const std::int64_t m = cellsAlong(c->overset_margin_m, c->car_cell_size_m);
    const std::int64_t below = cellsAlong(0.5 * c->ground_clearance_m, c->car_cell_size_m);
    const std::int64_t nx = cellsAlong(bx, c->car_cell_size_m) + 2 * m;
    const std::int64_t nz = cellsAlong(c->car_height_m, c->car_cell_size_m) + m + below;
    c->car_cells += nx * nz - cellsAlong(bx, c->car_cell_size_m) *
                                  cellsAlong(c->car_height_m, c->car_cell_size_m);
  }
  if (c->background_cells + c->car_cells > kMaxCells) {
    of.fail("cell_size_m", metres(c->cell_size_m) + " gives " +
                               std::to_string(c->background_cells + c->car_cells) +
                               " cells; allowed: at most " + std::to_string(kMaxCells) +
                               " for a 2D case");
  }
}

/// The geometry checks of the generator: each names the key to change.
void checkMeshable(const ConfigNode& of, const railcosim::config::SharedCase& shared,
                   OpenFoamCase* c) {
  checkCarMesh(of, c);
  placeCarBodies(of, c);
  checkDomain(of, shared, c);
  countCells(of, c);
}

}  // namespace

bool isOpenFoamCase(const railcosim::config::CaseDocument& doc) {
  const ConfigNode root = doc.root();
  try {
    const auto fluid = root.optionalChild("fluid");
    return fluid && fluid->getString("model", "") == "openfoam";
  } catch (const railcosim::config::ConfigError&) {
    return false;  // a malformed fluid section: the reader that checks it says why
  }
}

OpenFoamCase readOpenFoamCase(const railcosim::config::CaseDocument& doc) {
  const ConfigNode root = doc.root();
  const railcosim::config::SharedCase shared = railcosim::config::SharedCaseReader::read(doc);
  OpenFoamCase c;
  c.t_end_s = shared.run.t_end_s;
  c.dt_s = shared.run.dt_s;
  readTrain(root, shared, &c);

  const ConfigNode fluid = root.child("fluid");
  fluid.getEnum("model", {"openfoam"});
  if (const auto atm = fluid.optionalChild("atmosphere")) {
    c.pressure_pa = atm->getDouble("pressure_pa", Bounds::between(5e4, 1.2e5), c.pressure_pa);
    c.temperature_k =
        atm->getDouble("temperature_k", Bounds::between(220.0, 330.0), c.temperature_k);
    atm->finish();
  }
  // Keys of fluid_node's tunnel1d model: allowed (a case may extend one written for fluid_node)
  // and not used.
  fluid.ignore({"cell_size_m", "cfl", "limiter", "time_integrator", "portal_entry", "wall_friction",
                "loads", "wave_diagram"});

  const ConfigNode of = fluid.child("openfoam");
  c.dimension = static_cast<int>(of.getInt("dimension", 2, 3, 2));
  if (c.dimension == 3) {
    of.fail("dimension",
            "3 is not generated yet (the 3D generator with snappyHexMesh car "
            "surfaces is future work, docs/openfoam.md); allowed: 2");
  }
  c.cell_size_m = of.getDouble("cell_size_m", Bounds::between(0.001, 10.0));
  c.car_cell_size_m = of.getDouble("car_cell_size_m", Bounds::between(0.001, 10.0), c.cell_size_m);
  c.overset_margin_m =
      of.getDouble("overset_margin_m", Bounds::between(0.001, 100.0), 4.0 * c.car_cell_size_m);
  c.car_height_m = of.getDouble("car_height_m", Bounds::between(0.1, 10.0));
  c.ground_clearance_m = of.getDouble("ground_clearance_m", Bounds::between(0.01, 5.0));
  c.cg_height_m = of.getDouble("cg_height_m", Bounds::between(0.0, 15.0),
                               c.ground_clearance_m + 0.5 * c.car_height_m);
  c.car_gap_m = of.getDouble("car_gap_m", Bounds::between(0.0, 20.0), 1.0);
  c.tunnel_height_m = c.car_height_m / c.blockage;
  c.span_m /= c.car_height_m;
  c.open_air_length_m = of.getDouble("open_air_length_m", Bounds::between(1.0, 1e5));
  c.open_air_height_m =
      of.getDouble("open_air_height_m", Bounds::between(0.1, 1e4), 2.0 * c.tunnel_height_m);
  const std::string turbulence =
      of.getEnum("turbulence", {"laminar", "kOmegaSST", "kEpsilon"}, "laminar");
  c.turbulence = turbulence == "laminar"     ? Turbulence::Laminar
                 : turbulence == "kOmegaSST" ? Turbulence::KOmegaSst
                                             : Turbulence::KEpsilon;
  c.processes = static_cast<int>(of.getInt("processes", 1, 4096, 1));
  c.write_interval_s =
      of.getDouble("write_interval_s", Bounds::aboveUpTo(0.0, c.t_end_s), c.t_end_s);
  c.ramp_time_s =
      of.getDouble("ramp_time_s", Bounds::between(0.0, c.t_end_s), std::min(0.1, 0.5 * c.t_end_s));
  c.verify_redo = of.getBool("verify_redo", false);
  of.finish();
  checkMeshable(of, shared, &c);
  readProbes(fluid, &c);
  fluid.finish();
  return c;
}

}  // namespace railcosim::openfoam::config
