// railcosim-contact: inspect a wheel–rail pair (geometry table, conicity) and creep laws.
// Prints CSV to stdout or --out FILE; docs/contact.md describes columns, frames and signs.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "dynamics_node/core/contact/ContactGeometry.hpp"
#include "dynamics_node/core/contact/Fastsim.hpp"
#include "dynamics_node/core/contact/LinearCreep.hpp"
#include "dynamics_node/core/contact/ShenHedrickElkins.hpp"
#include "dynamics_node/core/profiles/ProfileCatalog.hpp"
#include "dynamics_node/tools/CliParsing.hpp"

using namespace railcosim::dynamics;

namespace {

struct PairOptions {
  std::string wheel = "s1002", rail = "60e1", wheelRight, railRight;
  std::string inclination = "1/40";
  double gauge_mm = 1435.0, flangeBack_mm = 1360.0, r0_mm = 460.0, split_mm = -22.0;
};

void addPairOptions(CLI::App* app, PairOptions& o) {
  app->add_option("--wheel", o.wheel, "wheel profile: s1002 or a point file (S_mm F_mm)")
      ->capture_default_str();
  app->add_option("--rail", o.rail, "rail profile: 60e1, uic60, chn60 or a point file")
      ->capture_default_str();
  app->add_option("--wheel-right", o.wheelRight, "right wheel profile if different");
  app->add_option("--rail-right", o.railRight, "right rail profile if different");
  app->add_option("--inclination", o.inclination, "rail inclination 1/N (1/40, 1/20) or 0")
      ->capture_default_str();
  app->add_option("--gauge-mm", o.gauge_mm, "track gauge, 14 mm below the rail top")
      ->capture_default_str()
      ->check(CLI::Range(1000.0, 1700.0));
  app->add_option("--flange-back-mm", o.flangeBack_mm, "flange-back distance")
      ->capture_default_str()
      ->check(CLI::Range(900.0, 1690.0));
  app->add_option("--r0-mm", o.r0_mm, "wheel radius at the taping line")
      ->capture_default_str()
      ->check(CLI::Range(200.0, 700.0));
  app->add_option("--flange-split-mm", o.split_mm,
                  "wheel S separating flange (below) from tread contact slot")
      ->capture_default_str()
      ->check(CLI::Range(-69.0, 0.0));
}

struct Pair {
  std::unique_ptr<profiles::Profile> wl, rl, wr, rr;
  contact::WheelsetTrackParams params;
  std::unique_ptr<contact::ContactGeometry> geom;
};

Pair makePair(const PairOptions& o) {
  Pair p;
  p.wl = profiles::ProfileCatalog::wheel(o.wheel);
  p.rl = profiles::ProfileCatalog::rail(o.rail);
  p.wr = profiles::ProfileCatalog::wheel(o.wheelRight.empty() ? o.wheel : o.wheelRight);
  p.rr = profiles::ProfileCatalog::rail(o.railRight.empty() ? o.rail : o.railRight);
  p.params.gauge_mm = o.gauge_mm;
  p.params.flangeBack_mm = o.flangeBack_mm;
  p.params.r0_mm = o.r0_mm;
  p.params.inclination_rad = tools::parseInclination(o.inclination, "--inclination");
  p.params.flangeSplit_mm = o.split_mm;
  p.params.validate();
  p.geom = std::make_unique<contact::ContactGeometry>(*p.wl, *p.rl, *p.wr, *p.rr, p.params);
  return p;
}

std::ostream& output(const std::string& path, std::ofstream& file) {
  if (path.empty()) return std::cout;
  file.open(path);
  if (!file) throw std::invalid_argument("--out: cannot write '" + path + "'");
  return file;
}

/// The `creep` subcommand's contact and creepages, in the units of the command line.
struct CreepOptions {
  std::string model = "fastsim";
  double aMm = 6, bMm = 4, fn = 6e4, mu = 0.3, gGpa = 82, nu = 0.28, xi = 0, eta = 0, phi = 0;
  int grid = 40;
};

CLI::App* addCreep(CLI::App& app, CreepOptions& o, std::string& out) {
  auto* k = app.add_subcommand("creep", "creep forces of one contact for one creepage set");
  k->add_option("--model", o.model, "fastsim | linear | she")
      ->capture_default_str()
      ->check(CLI::IsMember({"fastsim", "linear", "she"}));
  k->add_option("--a-mm", o.aMm, "semi-axis along the rolling direction")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 100.0));
  k->add_option("--b-mm", o.bMm, "lateral semi-axis")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 100.0));
  k->add_option("--fn-n", o.fn, "normal load")->capture_default_str()->check(CLI::Range(0.0, 1e7));
  k->add_option("--mu", o.mu, "friction coefficient")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 2.0));
  k->add_option("--g-gpa", o.gGpa, "shear modulus")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 500.0));
  k->add_option("--nu", o.nu, "Poisson ratio")->capture_default_str()->check(CLI::Range(0.0, 0.5));
  k->add_option("--xi", o.xi, "longitudinal creepage")
      ->capture_default_str()
      ->check(CLI::Range(-1.0, 1.0));
  k->add_option("--eta", o.eta, "lateral creepage")
      ->capture_default_str()
      ->check(CLI::Range(-1.0, 1.0));
  k->add_option("--phi-per-m", o.phi, "spin creepage [1/m]")
      ->capture_default_str()
      ->check(CLI::Range(-100.0, 100.0));
  k->add_option("--grid", o.grid, "FASTSIM strips = elements per strip")
      ->capture_default_str()
      ->check(CLI::Range(4, 400));
  k->add_option("--out", out, "write CSV to this file instead of stdout");
  return k;
}

/// `geometry`: the rigid contact solution for each lateral displacement in yRange.
void writeGeometry(std::ostream& os, const PairOptions& geo, const std::string& yRange) {
  const auto ys = tools::parseRange(yRange, "--y-mm");
  const Pair p = makePair(geo);
  os << "y_mm,roll_rad,dz_mm,r_left_mm,r_right_mm,delta_r_mm,gamma_left_rad,"
        "gamma_right_rad,contact_left_wheel_mm,contact_right_wheel_mm,contact_left_rail_mm,"
        "contact_right_rail_mm,points_left,points_right\n";
  char buf[512];
  for (double y : ys) {
    const auto rc = p.geom->solveRigid(y);
    const auto& L = rc.leftContact();
    const auto& R = rc.rightContact();
    std::snprintf(
        buf, sizeof buf, "%.4f,%.9e,%.6f,%.6f,%.6f,%.6f,%.8f,%.8f,%.4f,%.4f,%.4f,%.4f,%d,%d\n", y,
        rc.roll_rad, rc.dz_mm, L.radius_mm, R.radius_mm, rc.deltaR_mm(), L.gamma_rad, R.gamma_rad,
        L.sWheel_mm, R.sWheel_mm, L.sRail_mm, R.sRail_mm, rc.pointsLeft, rc.pointsRight);
    os << buf;
  }
}

/// `conicity`: the equivalent conicity for each amplitude in ampRange.
void writeConicity(std::ostream& os, const PairOptions& con, const std::string& ampRange) {
  const auto amps = tools::parseRange(ampRange, "--amplitude-mm");
  for (double a : amps) {
    if (!(a > 0.0 && a <= 15.0)) {
      throw std::invalid_argument("--amplitude-mm: values must be in (0, 15] mm");
    }
  }
  const Pair p = makePair(con);
  os << "amplitude_mm,conicity\n";
  char buf[512];
  for (double a : amps) {
    std::snprintf(buf, sizeof buf, "%.4f,%.6f\n", a, p.geom->equivalentConicity(a));
    os << buf;
  }
}

/// `creep`: the forces of the chosen creep law.
void writeCreep(std::ostream& os, const CreepOptions& o) {
  contact::CreepInput in;
  in.a_m = o.aMm * 1e-3;
  in.b_m = o.bMm * 1e-3;
  in.normalLoad_N = o.fn;
  in.friction = o.mu;
  in.shearModulus_Pa = o.gGpa * 1e9;
  in.poisson = o.nu;
  in.xi = o.xi;
  in.eta = o.eta;
  in.phi_1pm = o.phi;
  contact::CreepForce f;
  if (o.model == "linear") {
    f = contact::LinearCreep::forces(in);
  } else if (o.model == "she") {
    f = contact::ShenHedrickElkins::forces(in);
  } else {
    f = contact::Fastsim(o.grid, o.grid).forces(in);
  }
  os << "fx_n,fy_n,mz_nm\n";
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.6e,%.6e,%.6e\n", f.fx_N, f.fy_N, f.mz_Nm);
  os << buf;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"railcosim-contact: wheel-rail contact geometry, conicity and creep forces"};
  app.require_subcommand(1);
  std::string out;
  app.add_option("--out", out, "write CSV to this file instead of stdout");

  PairOptions geo;
  std::string yRange = "-10:10:0.5";
  auto* g = app.add_subcommand("geometry", "rigid contact geometry over lateral displacement y");
  addPairOptions(g, geo);
  g->add_option("--y-mm", yRange, "lateral displacement START:STOP:STEP or VALUE (+ left)")
      ->capture_default_str();
  g->add_option("--out", out, "write CSV to this file instead of stdout");

  PairOptions con;
  std::string ampRange = "3";
  auto* c = app.add_subcommand("conicity", "equivalent conicity (EN 15302, harmonic)");
  addPairOptions(c, con);
  c->add_option("--amplitude-mm", ampRange, "lateral amplitude VALUE or START:STOP:STEP")
      ->capture_default_str();
  c->add_option("--out", out, "write CSV to this file instead of stdout");

  CreepOptions creep;
  auto* k = addCreep(app, creep, out);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    std::ofstream file;
    std::ostream& os = output(out, file);
    if (*g) {
      writeGeometry(os, geo, yRange);
    } else if (*c) {
      writeConicity(os, con, ampRange);
    } else if (*k) {
      writeCreep(os, creep);
    }
  } catch (const std::exception& e) {
    std::cerr << "railcosim-contact: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
