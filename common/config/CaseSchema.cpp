#include "common/config/CaseSchema.hpp"

#include <cctype>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>

namespace railcosim::config {
namespace {

using Kind = CaseKey::Kind;

CaseKey number(std::string path, Bounds b, double def, std::string meaning,
               std::string usedBy = "") {
  CaseKey k;
  k.path = std::move(path);
  k.kind = Kind::Number;
  k.bounds = b;
  k.defaultNumber = def;
  k.meaning = std::move(meaning);
  k.usedBy = std::move(usedBy);
  return k;
}
CaseKey required(CaseKey k) {
  k.required = true;
  return k;
}
CaseKey note(CaseKey k, std::string defaultNote) {
  k.defaultNote = std::move(defaultNote);
  return k;
}
CaseKey numberRequired(std::string path, Bounds b, std::string meaning, std::string usedBy = "") {
  return required(number(std::move(path), b, 0.0, std::move(meaning), std::move(usedBy)));
}
CaseKey integer(std::string path, std::int64_t lo, std::int64_t hi, std::int64_t def,
                std::string meaning) {
  CaseKey k;
  k.path = std::move(path);
  k.kind = Kind::Integer;
  k.minInt = lo;
  k.maxInt = hi;
  k.defaultInt = def;
  k.meaning = std::move(meaning);
  return k;
}
CaseKey boolean(std::string path, bool def, std::string meaning) {
  CaseKey k;
  k.path = std::move(path);
  k.kind = Kind::Bool;
  k.defaultBool = def;
  k.meaning = std::move(meaning);
  return k;
}
CaseKey text(std::string path, std::string def, std::string meaning) {
  CaseKey k;
  k.path = std::move(path);
  k.kind = Kind::String;
  k.defaultString = std::move(def);
  k.meaning = std::move(meaning);
  return k;
}
CaseKey choice(std::string path, std::vector<std::string> allowed, std::string def,
               std::string meaning) {
  CaseKey k;
  k.path = std::move(path);
  k.kind = Kind::Enum;
  k.allowed = std::move(allowed);
  k.defaultString = std::move(def);
  k.required = k.defaultString.empty();
  k.meaning = std::move(meaning);
  return k;
}
CaseKey section(std::string path, std::string meaning, bool isRequired = false) {
  CaseKey k;
  k.path = std::move(path);
  k.kind = Kind::Section;
  k.required = isRequired;
  k.meaning = std::move(meaning);
  return k;
}
CaseKey list(std::string path, std::int64_t lo, std::int64_t hi, std::string meaning) {
  CaseKey k;
  k.path = std::move(path);
  k.kind = Kind::List;
  k.minInt = lo;
  k.maxInt = hi;
  k.required = true;
  k.meaning = std::move(meaning);
  return k;
}

const double kInf = std::numeric_limits<double>::infinity();

/// `run`: the time window and the coupler's waits.
std::vector<CaseKey> runKeys() {
  return {
      section("run", "the physical time window and the coupler's waits", true),
      numberRequired("run.t_end_s", Bounds::aboveUpTo(0.0, 1.0e5),
                     "end of the simulated time; time starts at 0"),
      numberRequired("run.dt_s", Bounds::aboveUpTo(0.0, 1.0),
                     "physical (coupling) step; run.t_end_s must be a whole multiple of it, at "
                     "most 1e8 steps"),
      number("run.progress_interval_s", Bounds::aboveUpTo(0.0, 3600.0), 2.0,
             "wall seconds between progress lines in the coupler log"),
      section("run.timeouts", "bounds of every wait of the coupler"),
      number("run.timeouts.startup_s", Bounds::aboveUpTo(0.0, 3600.0), 60.0,
             "nodes must be READY within this"),
      number("run.timeouts.sample_s", Bounds::aboveUpTo(0.0, 86400.0), 300.0,
             "one solver answer must arrive within this"),
      number("run.timeouts.peer_s", Bounds::between(0.5, 60.0), 2.5,
             "heartbeat silence after which a node is lost"),
  };
}

/// `train`: speed, start, shape and cars.
std::vector<CaseKey> trainKeys() {
  return {
      section("train", "the train: speed, start, shape and its cars (bodies)", true),
      note(number("train.speed_m_s", Bounds::aboveUpTo(0.0, 200.0), 0.0, "constant running speed",
                  "fluid, dynamics"),
           "required by the fluid and dynamics nodes"),
      number("train.nose_start_x_m", Bounds::between(-1.0e5, 1.0e5), 0.0,
             "nose position at t = 0 in the track frame (tunnel entrance portal at x = 0)"),
      note(
          number("train.area_m2", Bounds::aboveUpTo(0.0, 50.0), 0.0, "cross-section area", "fluid"),
          "required by the fluid node"),
      note(number("train.perimeter_m", Bounds::aboveUpTo(0.0, 50.0), 0.0,
                  "wetted perimeter of the cross-section", "fluid"),
           "required by the fluid node"),
      note(number("train.nose_length_m", Bounds::aboveUpTo(0.0, 50.0), 0.0,
                  "nose tip to full section; at most the head car's length", "fluid"),
           "required by the fluid node"),
      note(number("train.tail_length_m", Bounds::aboveUpTo(0.0, 50.0), 0.0,
                  "full section to tail tip; at most the tail car's length; nose + tail at "
                  "most the train length",
                  "fluid"),
           "required by the fluid node"),
      note(number("train.nose_loss_coefficient", Bounds::between(0.0, 2.0), 0.0,
                  "total-pressure loss of the annulus flow past the nose", "fluid"),
           "required by the fluid node"),
      note(number("train.tail_loss_coefficient", Bounds::between(0.0, 2.0), 0.0,
                  "total-pressure loss at the tail", "fluid"),
           "nose_loss_coefficient"),
      note(number("train.skin_friction_coefficient", Bounds::between(0.0, 0.05), 0.0,
                  "train skin friction coefficient", "fluid"),
           "required by the fluid node"),
      list("train.cars", 1, 32, "the car bodies, head car first"),
      [] {
        CaseKey k = text("train.cars[].name", "",
                         "body name: letters, digits, `_`, `-`; unique; prefixes the result "
                         "columns (`head_z_m`)");
        k.required = true;
        return k;
      }(),
      note(number("train.cars[].length_m", Bounds::aboveUpTo(0.0, 100.0), 0.0, "car length",
                  "fluid, dynamics"),
           "required by the fluid and dynamics nodes"),
  };
}

/// `tunnel`: geometry and portals.
std::vector<CaseKey> tunnelKeys() {
  return {
      section("tunnel", "the tunnel (fluid model tunnel1d; optional otherwise)"),
      numberRequired("tunnel.length_m", Bounds::between(10.0, 1.0e5), "portal to portal"),
      numberRequired("tunnel.area_m2", Bounds::aboveUpTo(0.0, 1000.0),
                     "free cross-section; train.area_m2 / tunnel.area_m2 must be below 0.6"),
      numberRequired("tunnel.perimeter_m", Bounds::aboveUpTo(0.0, 500.0), "wetted perimeter"),
      numberRequired("tunnel.roughness_m", Bounds::between(0.0, 0.5),
                     "equivalent sand roughness of the lining; below D_h / 10"),
      section("tunnel.portal", "portal boundary conditions"),
      number("tunnel.portal.entry_loss_coefficient", Bounds::between(0.0, 5.0), 0.5,
             "loss of the flow into the tunnel"),
      number("tunnel.portal.end_correction_factor", Bounds::between(0.0, 2.0), 0.61,
             "acoustic end correction delta = factor * sqrt(A / pi)"),
      boolean("tunnel.portal.radiation", true, "radiation impedance at the open ends"),
  };
}

/// `coupling`: scheme, acceleration, convergence and checkpoints.
std::vector<CaseKey> couplingKeys() {
  const Bounds tol = Bounds::aboveUpTo(0.0, 1.0);
  return {
      section("coupling",
              "how fluid and dynamics are coupled (coupler); required for a coupled run"),
      choice("coupling.mode", {"none", "one_way", "explicit", "implicit"}, "",
             "see docs/protocol.md section 4"),
      choice("coupling.scheme", {"serial", "parallel"}, "serial",
             "Gauss-Seidel (fluid first) or Jacobi"),
      choice("coupling.acceleration", {"constant", "aitken", "iqn_ils"}, "iqn_ils",
             "fixed-point acceleration (implicit)"),
      number("coupling.relaxation", Bounds::aboveUpTo(0.0, 2.0), 0.5,
             "constant omega; Aitken's initial omega; IQN-ILS first-iteration omega"),
      section("coupling.iqn_ils", "IQN-ILS settings (validated even when not selected)"),
      integer("coupling.iqn_ils.max_columns", 1, 500, 50, "least-squares columns kept"),
      integer("coupling.iqn_ils.reuse_steps", 0, 100, 8, "past steps whose columns are reused"),
      number("coupling.iqn_ils.filter_epsilon", Bounds::aboveUpTo(0.0, 0.5), 1e-10,
             "QR2 filter threshold"),
      number("coupling.tolerance", tol, 1e-6,
             "relative residual tolerance of kinematics and loads"),
      section("coupling.kinematics_tolerance", "per-quantity override of the tolerance"),
      note(number("coupling.kinematics_tolerance.relative", tol, 1e-6,
                  "relative tolerance of the kinematics"),
           "coupling.tolerance"),
      number("coupling.kinematics_tolerance.absolute", Bounds::between(0.0, kInf), 0.0,
             "RMS of the unscaled residual in SI units (0 = unused)"),
      section("coupling.loads_tolerance", "per-quantity override of the tolerance"),
      note(
          number("coupling.loads_tolerance.relative", tol, 1e-6, "relative tolerance of the loads"),
          "coupling.tolerance"),
      number("coupling.loads_tolerance.absolute", Bounds::between(0.0, kInf), 0.0,
             "RMS of the unscaled residual in SI units (0 = unused)"),
      integer("coupling.min_iterations", 1, 1000, 1, "at most max_iterations"),
      integer("coupling.max_iterations", 1, 1000, 50, "a step is accepted unconverged at this cap"),
      boolean(
          "coupling.accept_on_loads", false,
          "implicit serial coupling (not used otherwise): accept once the fluid's answer to the "
          "dynamics' last motion moves the loads by less than the loads tolerance (one "
          "dynamics advance fewer per step)"),
      choice("coupling.predictor", {"constant", "linear", "quadratic"}, "linear",
             "extrapolation for sub-iteration 0 (and the explicit exchange)"),
      section("coupling.divergence", "when a step counts as diverged"),
      number("coupling.divergence.growth_factor", Bounds::aboveUpTo(1.0, 1e300), 1e4,
             "residual above this times the step's smallest: diverged"),
      integer("coupling.divergence.growth_iterations", 2, 1000, 5,
              "consecutive increases: diverged"),
      section("coupling.checkpoint",
              "checkpoints for a restart (docs/restart.md); off unless an interval is set"),
      integer("coupling.checkpoint.interval_steps", 0, 1000000000, 0,
              "a checkpoint every this many accepted steps, and at the last (0 = off)"),
      number("coupling.checkpoint.interval_s", Bounds::between(0.0, 1e9), 0.0,
             "or every this much simulated time, a whole multiple of run.dt_s (0 = off)"),
      integer("coupling.checkpoint.keep", 1, 1000, 2, "complete checkpoints kept, newest"),
  };
}

/// `launch`: run_case.sh's default node commands.
std::vector<CaseKey> launchKeys() {
  return {
      section("launch", "default node commands of run_case.sh"),
      text("launch.fluid", "",
           "fluid-role command: a program in the build's bin folder or a path, plus arguments"),
      text("launch.dynamics", "", "dynamics-role command"),
  };
}

/// Every key of the shared sections, in the order of the generated documentation.
std::vector<CaseKey> declare() {
  std::vector<CaseKey> keys;
  for (auto part : {runKeys, trainKeys, tunnelKeys, couplingKeys, launchKeys}) {
    std::vector<CaseKey> p = part();
    keys.insert(keys.end(), std::make_move_iterator(p.begin()), std::make_move_iterator(p.end()));
  }
  return keys;
}

}  // namespace

const std::vector<std::string>& CaseSchema::sections() {
  static const std::vector<std::string> s = {
      "run", "train", "tunnel", "coupling", "launch", "fluid", "dynamics", "verification", "nodes"};
  return s;
}

const std::vector<CaseKey>& CaseSchema::keys() {
  static const std::vector<CaseKey> k = declare();
  return k;
}

const CaseKey* CaseSchema::find(const std::string& path) {
  static const std::map<std::string, const CaseKey*> index = [] {
    std::map<std::string, const CaseKey*> m;
    for (const CaseKey& k : keys()) m[k.path] = &k;
    return m;
  }();
  const auto it = index.find(path);
  return it == index.end() ? nullptr : it->second;
}

std::string CaseSchema::markdown() {
  std::ostringstream os;
  os << "<!-- generated from common/config/CaseSchema.cpp by `coupler_node --print-schema`; "
        "CaseSchemaDocTest keeps it equal -->\n";
  os << "Top-level sections: ";
  for (std::size_t i = 0; i < sections().size(); ++i) {
    os << (i ? ", " : "") << '`' << sections()[i] << '`';
  }
  os << " (and `extends`). Any other key is an error.\n";
  std::string current;
  for (const CaseKey& k : keys()) {
    const std::string top = k.path.substr(0, k.path.find('.'));
    if (top != current) {
      current = top;
      const CaseKey* s = find(top);
      os << "\n### `" << top << "`" << (s && s->required ? " (required)" : "") << "\n";
      if (s) {
        std::string m = s->meaning;
        if (!m.empty()) m[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(m[0])));
        os << m << ".\n";
      }
      os << "\n| key | allowed | default | meaning |\n|---|---|---|---|\n";
      continue;
    }
    os << "| `" << k.path << "` | " << k.typeText() << " | " << k.defaultText() << " | "
       << k.meaning << " |\n";
  }
  return os.str();
}

}  // namespace railcosim::config
