#include "dynamics_node/config/DynamicsCaseReader.hpp"

#include <cmath>
#include <filesystem>

#include <sstream>

#include "common/config/BoundedFile.hpp"
#include "common/config/InputLimits.hpp"
#include "common/config/SharedCaseReader.hpp"
#include "dynamics_node/config/VehicleFileReader.hpp"
#include "dynamics_node/core/profiles/ProfileCatalog.hpp"
#include "dynamics_node/core/track/MovingTrackSection.hpp"
#include "dynamics_node/io/IrregularityCsv.hpp"

namespace railcosim::dynamics::config {
namespace {

using railcosim::config::Bounds;
using railcosim::config::ConfigNode;

std::string resolve(const std::string& caseSource, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(caseSource).parent_path() / p).lexically_normal().string();
}

constexpr const char* kNode = "dynamics_node";

std::string shortNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
constexpr double kMaxStep_s = 0.1;
constexpr double kMinSpeed_m_s = 1.0;
/// Default period of a generated irregularity [m]: the value every paper case (<= 7.6 s at
/// 100 m/s) had before it stopped depending on run.t_end_s, so their tracks are unchanged.
constexpr double kDefaultIrregularityPeriod_m = 2000.0;

/// A built-in profile name or a point file: the file is read (bounded) and parsed now.
void checkProfile(const ConfigNode& n, const std::string& key, const std::string& nameOrPath,
                  bool wheel) {
  try {
    if (!profiles::ProfileCatalog::isBuiltIn(nameOrPath, wheel)) {
      railcosim::config::BoundedFile::read(
          nameOrPath, railcosim::config::InputLimits::kMaxDataFileBytes, "profile file");
    }
    if (wheel) {
      profiles::ProfileCatalog::wheel(nameOrPath);
    } else {
      profiles::ProfileCatalog::rail(nameOrPath);
    }
  } catch (const std::exception& e) {
    n.fail(key, e.what());
  }
}

vehicle::WheelRailSpec readWheelRail(const ConfigNode& n, const std::string& caseSource) {
  vehicle::WheelRailSpec w;
  w.wheelProfile = n.getString("wheel_profile", w.wheelProfile);
  w.railProfile = n.getString("rail_profile", w.railProfile);
  // A point file is named relative to the case file, like every other file a case names.
  if (!profiles::ProfileCatalog::isBuiltIn(w.wheelProfile, true)) {
    w.wheelProfile = resolve(caseSource, w.wheelProfile);
  }
  if (!profiles::ProfileCatalog::isBuiltIn(w.railProfile, false)) {
    w.railProfile = resolve(caseSource, w.railProfile);
  }
  checkProfile(n, "wheel_profile", w.wheelProfile, true);
  checkProfile(n, "rail_profile", w.railProfile, false);
  w.gauge_mm = n.getDouble("gauge_mm", Bounds::between(1000.0, 1700.0), w.gauge_mm);
  w.flangeBack_mm = n.getDouble("flange_back_mm", Bounds::between(900.0, 1650.0), w.flangeBack_mm);
  w.r0_mm = n.getDouble("r0_mm", Bounds::between(200.0, 700.0), w.r0_mm);
  const double inv = n.getDouble("rail_inclination_inverse", Bounds::between(0.0, 1000.0), 40.0);
  if (inv != 0.0 && inv < 5.0) {
    n.fail("rail_inclination_inverse",
           "value " + std::to_string(inv) + " is steeper than 1:5; allowed: 0 (upright) or >= 5");
  }
  w.inclination_rad = inv == 0.0 ? 0.0 : std::atan(1.0 / inv);
  // [0.1, 1]: measured wheel-rail adhesion lies between ~0.1 (wet, contaminated rail) and ~0.6
  // (dry); below 0.1 the model's loaded static equilibrium at speed is not found (docs/vehicle.md
  // §7 keys).
  w.friction = n.getDouble("friction", Bounds::between(0.1, 1.0), w.friction);
  const std::string model =
      n.getEnum("creep_model", {"shen_hedrick_elkins", "linear", "fastsim"}, "shen_hedrick_elkins");
  w.creepModel = model == "linear"    ? contact::CreepModel::Linear
                 : model == "fastsim" ? contact::CreepModel::Fastsim
                                      : contact::CreepModel::ShenHedrickElkins;
  if (w.flangeBack_mm >= w.gauge_mm) {
    n.fail("flange_back_mm",
           "value " + std::to_string(w.flangeBack_mm) + " must be smaller than gauge_mm");
  }
  n.finish();
  return w;
}

/// `dynamics.track`: rigid (default) or the slab track of docs/track.md §8. The bounds bracket
/// the published range of each quantity for ballastless track with a margin; outside them the
/// moving section is no longer a track model (and its fit may fail).
vehicle::TrackSpec readTrack(const ConfigNode& n) {
  vehicle::TrackSpec t;
  const std::string model = n.getEnum("model", {"rigid", "slab"}, "rigid");
  t.model = model == "slab" ? vehicle::TrackModel::Slab : vehicle::TrackModel::Rigid;
  if (auto sn = n.optionalChild("slab")) {
    track::SlabTrackParams& p = t.slab;
    p.railMass_kg_m =
        sn->getDouble("rail_mass_kg_m", Bounds::between(30.0, 100.0), p.railMass_kg_m);
    p.railYoungModulus_Pa = sn->getDouble("rail_young_modulus_pa", Bounds::between(1.5e11, 2.5e11),
                                          p.railYoungModulus_Pa);
    p.railVerticalInertia_m4 = sn->getDouble("rail_vertical_inertia_m4",
                                             Bounds::between(1e-5, 1e-4), p.railVerticalInertia_m4);
    p.railLateralInertia_m4 = sn->getDouble("rail_lateral_inertia_m4", Bounds::between(1e-6, 5e-5),
                                            p.railLateralInertia_m4);
    p.fastenerSpacing_m =
        sn->getDouble("fastener_spacing_m", Bounds::between(0.3, 1.0), p.fastenerSpacing_m);
    p.padVerticalStiffness_N_m = sn->getDouble(
        "pad_vertical_stiffness_n_m", Bounds::between(5e6, 1e9), p.padVerticalStiffness_N_m);
    p.padVerticalDamping_Ns_m = sn->getDouble("pad_vertical_damping_ns_m",
                                              Bounds::between(1e3, 1e6), p.padVerticalDamping_Ns_m);
    p.padLateralStiffness_N_m = sn->getDouble("pad_lateral_stiffness_n_m",
                                              Bounds::between(5e6, 1e9), p.padLateralStiffness_N_m);
    p.padLateralDamping_Ns_m = sn->getDouble("pad_lateral_damping_ns_m", Bounds::between(1e3, 1e6),
                                             p.padLateralDamping_Ns_m);
    p.slabMass_kg_m =
        sn->getDouble("slab_mass_kg_m", Bounds::between(100.0, 5000.0), p.slabMass_kg_m);
    p.slabYoungModulus_Pa =
        sn->getDouble("slab_young_modulus_pa", Bounds::between(1e10, 6e10), p.slabYoungModulus_Pa);
    p.slabVerticalInertia_m4 = sn->getDouble("slab_vertical_inertia_m4",
                                             Bounds::between(1e-5, 1e-2), p.slabVerticalInertia_m4);
    p.supportStiffness_N_m2 = sn->getDouble("support_stiffness_n_m2", Bounds::between(1e7, 1e11),
                                            p.supportStiffness_N_m2);
    p.supportDamping_Ns_m2 =
        sn->getDouble("support_damping_ns_m2", Bounds::between(0.0, 1e7), p.supportDamping_Ns_m2);
    sn->finish();
  }
  t.fitBand_Hz = n.getDouble("fit_band_hz", Bounds::between(20.0, 500.0), t.fitBand_Hz);
  n.finish();
  if (t.model == vehicle::TrackModel::Slab) {
    try {
      track::MovingTrackSection::fit(t.slab, t.fitBand_Hz);  // --check finds an unfit set
    } catch (const std::exception& e) {
      n.fail("slab", e.what());
    }
  }
  return t;
}

/// `dynamics.vehicle` inline (self-contained case text, as the coupler publishes it to nodes on
/// other machines) or `dynamics.vehicle_file` next to the case (same file system).
void readVehicle(const ConfigNode& dyn, const std::string& caseSource, DynamicsCase& dc) {
  if (dyn.has("vehicle") == dyn.has("vehicle_file")) {
    dyn.fail("vehicle",
             "give exactly one of dynamics.vehicle (inline parameters) and "
             "dynamics.vehicle_file (a vehicle parameter file)");
  }
  if (dyn.has("vehicle")) {
    dc.train.vehicle = VehicleFileReader::read(dyn.child("vehicle"));
  } else {
    dc.vehicleFile = resolve(caseSource, dyn.getString("vehicle_file"));
    // Read once (bounded, through CaseDocument::fromFile); any error is also located at the key
    // that names the file.
    try {
      dc.train.vehicle = VehicleFileReader::read(dc.vehicleFile);
    } catch (const railcosim::config::ConfigError& e) {
      dyn.fail("vehicle_file", e.what());
    }
  }
  if (dyn.has("anti_yaw_dampers"))
    dc.train.vehicle.antiYawDampers = dyn.getBool("anti_yaw_dampers");
}

/// Every car must be longer than the vehicle's outer axle span.
void checkCarLengths(const std::vector<ConfigNode>& cars, const vehicle::TrainSpec& train) {
  const double bogieExtent_m =
      2.0 * train.vehicle.bogieSemiSpacing_m + 2.0 * train.vehicle.semiWheelbase_m;
  for (std::size_t k = 0; k < train.cars.size(); ++k) {
    if (bogieExtent_m >= train.cars[k].length_m) {
      cars[k].fail("length_m", "value " + shortNumber(train.cars[k].length_m) +
                                   " is too short for dynamics_node: the vehicle's outer axles "
                                   "span " +
                                   shortNumber(bogieExtent_m) +
                                   " m (layout.bogie_semi_spacing_m, semi_wheelbase_m); allowed: "
                                   "longer than that");
    }
  }
}

/// The generation keys of `dynamics.irregularity` and their mutual limits.
void readGeneration(const ConfigNode& irr, IrregularitySpec& s) {
  s.spectrum =
      irr.getEnum("spectrum", {"china-ballastless", "german-low", "german-high"}, s.spectrum);
  s.generation.seed = static_cast<std::uint64_t>(irr.getInt("seed", 0, 2147483647, 1));
  s.generation.dx_m = irr.getDouble("dx_m", Bounds::aboveUpTo(0.0, 1.0), 0.25);
  s.generation.lambdaMin_m = irr.getDouble("lambda_min_m", Bounds::aboveUpTo(0.0, 1000.0), 1.0);
  s.generation.lambdaMax_m = irr.getDouble("lambda_max_m", Bounds::aboveUpTo(0.0, 10000.0), 120.0);
  // The period of the generated sample: a fixed default, never derived from the run (the FFT
  // lines, hence the whole sample, depend on it; docs/track.md §3). Longer runs see it again.
  s.generation.length_m =
      irr.getDouble("length_m", Bounds::aboveUpTo(0.0, 1e6), kDefaultIrregularityPeriod_m);
  if (s.generation.lambdaMin_m < 2.0 * s.generation.dx_m) {
    irr.fail("lambda_min_m", "value " + std::to_string(s.generation.lambdaMin_m) +
                                 " is below 2·dx_m (Nyquist); allowed: >= " +
                                 std::to_string(2.0 * s.generation.dx_m));
  }
  if (s.generation.lambdaMax_m <= s.generation.lambdaMin_m ||
      s.generation.lambdaMax_m > s.generation.length_m) {
    irr.fail("lambda_max_m", "value " + std::to_string(s.generation.lambdaMax_m) +
                                 " must be in (lambda_min_m, length_m]");
  }
  if (s.source == IrregularitySpec::Source::Spectrum) {
    try {
      s.generation.validate();  // the generator's own limits (sample count), at --check time
    } catch (const std::exception& e) {
      irr.fail("length_m", e.what());
    }
  }
}

/// `dynamics.irregularity`: a generated sample, a measured CSV file (read and checked here) or
/// none, with its scale and the ramp in.
void readIrregularity(const ConfigNode& irr, const std::string& caseSource, DynamicsCase& dc) {
  IrregularitySpec& s = dc.irregularity;
  const std::string src = irr.getEnum("source", {"spectrum", "csv", "none"}, "spectrum");
  s.source = src == "csv"    ? IrregularitySpec::Source::Csv
             : src == "none" ? IrregularitySpec::Source::None
                             : IrregularitySpec::Source::Spectrum;
  readGeneration(irr, s);
  if (s.source == IrregularitySpec::Source::Csv) {
    s.file = resolve(caseSource, irr.getString("file"));
    // Read and checked here, so --check finds a bad file and the run reads it once.
    try {
      std::istringstream in(railcosim::config::BoundedFile::read(
          s.file, railcosim::config::InputLimits::kMaxDataFileBytes, "irregularity file"));
      s.csvSample = io::IrregularityCsv::read(in, s.file);
    } catch (const std::exception& e) {
      irr.fail("file", e.what());
    }
  }
  s.scale = irr.getDouble("scale", Bounds::between(0.0, 10.0), 1.0);
  s.lateral = irr.getEnum("components", {"vertical_lateral", "vertical"}, "vertical_lateral") ==
              "vertical_lateral";
  dc.settings.rampLength_m = irr.getDouble("ramp_length_m", Bounds::between(0.0, 1000.0), 20.0);
  if (dc.settings.rampLength_m == 0.0) dc.settings.rampLength_m = 1e-9;
  irr.finish();
}

void readIntegrator(const ConfigNode& in, vehicle::IntegratorSettings& s) {
  s.substeps = static_cast<int>(in.getInt("substeps", 1, 100, s.substeps));
  s.relTol = in.getDouble("rel_tol", Bounds::between(1e-10, 1e-2), s.relTol);
  s.maxNewtonIterations =
      static_cast<int>(in.getInt("max_newton_iterations", 2, 50, s.maxNewtonIterations));
  s.jacobianRefreshSteps =
      static_cast<int>(in.getInt("jacobian_refresh_steps", 0, 1000000, s.jacobianRefreshSteps));
  in.finish();
}

/// From `train`: the speed and the cars' names and lengths (the keys the fluid node shares).
std::vector<ConfigNode> readTrain(const ConfigNode& train,
                                  const railcosim::config::SharedCase& shared, DynamicsCase& dc) {
  using railcosim::config::SharedCaseReader;
  dc.train.speed_mps = SharedCaseReader::require(shared.train.speed_m_s, train, "speed_m_s", kNode,
                                                 "the wheelsets roll along the track at it");
  std::vector<ConfigNode> cars = train.childList("cars", 1, 32);
  for (std::size_t k = 0; k < shared.train.cars.size(); ++k) {
    vehicle::CarSpec c;
    c.name = shared.train.cars[k].name;
    c.length_m = SharedCaseReader::require(shared.train.cars[k].length_m, cars[k], "length_m",
                                           kNode, "the bogies are placed in the car");
    dc.train.cars.push_back(c);
  }
  return cars;
}

}  // namespace

DynamicsCase readDynamicsCase(const railcosim::config::CaseDocument& doc) {
  const ConfigNode root = doc.root();
  const railcosim::config::SharedCase shared = railcosim::config::SharedCaseReader::read(doc);
  DynamicsCase dc;
  dc.t_end_s = shared.run.t_end_s;
  dc.dt_s = shared.run.dt_s;
  if (dc.dt_s > kMaxStep_s) {
    root.child("run").fail(
        "dt_s", "value " + shortNumber(dc.dt_s) +
                    " is above 0.1 s, the largest coupling step dynamics_node takes: the "
                    "wheel-rail contact is updated once per integrator step (docs/vehicle.md)");
  }

  const ConfigNode train = root.child("train");
  const std::vector<ConfigNode> cars = readTrain(train, shared, dc);
  const double noseStart = shared.train.noseStartX_m;

  const ConfigNode dyn = root.child("dynamics");
  readVehicle(dyn, doc.sourceName(), dc);
  checkCarLengths(cars, dc.train);
  if (dc.train.speed_mps < kMinSpeed_m_s) {
    train.fail("speed_m_s", "value " + shortNumber(dc.train.speed_mps) +
                                " is below 1 m/s, the lowest speed dynamics_node takes: its "
                                "creepages are normalised by the rolling speed");
  }
  dc.train.headTrackX0_m = dyn.getDouble("head_cg_start_x_m", Bounds::between(-1e5, 1e5),
                                         noseStart - 0.5 * dc.train.cars.front().length_m);
  dc.train.gravity_m_s2 = dyn.getDouble("gravity_m_s2", Bounds::between(9.7, 9.9), 9.81);

  if (auto wr = dyn.optionalChild("wheel_rail")) {
    dc.train.wheelRail = readWheelRail(*wr, doc.sourceName());
  }

  if (auto tr = dyn.optionalChild("track")) dc.train.track = readTrack(*tr);

  dc.irregularity.generation.length_m = kDefaultIrregularityPeriod_m;
  if (auto irr = dyn.optionalChild("irregularity")) readIrregularity(*irr, doc.sourceName(), dc);
  if (auto in = dyn.optionalChild("integrator")) readIntegrator(*in, dc.settings.integrator);
  const std::string li = dyn.getEnum("loads_interpolation", {"linear", "hold"}, "linear");
  dc.settings.loadInterpolation =
      li == "hold" ? vehicle::LoadInterpolation::Hold : vehicle::LoadInterpolation::Linear;
  dyn.finish();
  return dc;
}

}  // namespace railcosim::dynamics::config
