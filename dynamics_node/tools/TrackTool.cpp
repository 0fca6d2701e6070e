// railcosim-track: generate track irregularity samples from a spectrum, or check a sample's
// PSD (Welch) against the target, or print the slab track's receptances (continuous model,
// discrete-support FE model, moving section; docs/track.md §8). CSV to stdout or --out FILE.
#include <CLI/CLI.hpp>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "dynamics_node/core/track/ChinaBallastlessSpectrum.hpp"
#include "dynamics_node/core/track/DiscreteSupportTrack.hpp"
#include "dynamics_node/core/track/GermanSpectrum.hpp"
#include "dynamics_node/core/track/IrregularityGenerator.hpp"
#include "dynamics_node/core/track/MovingTrackSection.hpp"
#include "dynamics_node/core/track/TrackReceptance.hpp"
#include "dynamics_node/core/track/WelchPsd.hpp"
#include "dynamics_node/io/IrregularityCsv.hpp"

using namespace railcosim::dynamics::track;
using railcosim::dynamics::io::IrregularityCsv;

namespace {

std::unique_ptr<IrregularitySpectrum> spectrumByName(const std::string& n) {
  if (n == "china-ballastless") return std::make_unique<ChinaBallastlessSpectrum>();
  if (n == "german-low") return std::make_unique<GermanSpectrum>(GermanSpectrum::Level::Low);
  if (n == "german-high") return std::make_unique<GermanSpectrum>(GermanSpectrum::Level::High);
  throw std::invalid_argument("--spectrum: '" + n +
                              "' (allowed: china-ballastless, german-low, german-high)");
}

/// Everything the three subcommands read from the command line.
struct TrackToolOptions {
  std::string out, spectrum = "china-ballastless";
  GenerationParams gp;
  std::string file;
  double segment_m = 1024.0;
  double maxHz = 300.0, stepHz = 2.0;
};

CLI::App* addGenerate(CLI::App& app, TrackToolOptions& o) {
  auto* g = app.add_subcommand("generate", "reproducible sample from a spectrum and a seed");
  g->add_option("--spectrum", o.spectrum, "china-ballastless | german-low | german-high")
      ->capture_default_str()
      ->check(CLI::IsMember({"china-ballastless", "german-low", "german-high"}));
  g->add_option("--length-m", o.gp.length_m, "track length")->capture_default_str();
  g->add_option("--dx-m", o.gp.dx_m, "sample spacing")->capture_default_str();
  g->add_option("--seed", o.gp.seed, "random seed (unsigned 64-bit)")->capture_default_str();
  g->add_option("--lambda-min-m", o.gp.lambdaMin_m, "shortest wavelength")->capture_default_str();
  g->add_option("--lambda-max-m", o.gp.lambdaMax_m, "longest wavelength")->capture_default_str();
  g->add_option("--out", o.out, "write CSV to this file instead of stdout");
  return g;
}

void addPsd(CLI::App& app, TrackToolOptions& o) {
  auto* p = app.add_subcommand("psd", "Welch PSD of a sample CSV beside the target spectrum");
  p->add_option("FILE", o.file, "CSV with x_m,vertical_m,alignment_m,crosslevel_m,gauge_m")
      ->required();
  p->add_option("--spectrum", o.spectrum, "target spectrum")
      ->capture_default_str()
      ->check(CLI::IsMember({"china-ballastless", "german-low", "german-high"}));
  p->add_option("--segment-m", o.segment_m, "Welch segment length")->capture_default_str();
  p->add_option("--out", o.out, "write CSV to this file instead of stdout");
}

CLI::App* addReceptance(CLI::App& app, TrackToolOptions& o) {
  auto* r = app.add_subcommand(
      "receptance",
      "point receptances of the default slab track (SlabTrackParams, the paper case)");
  r->add_option("--max-hz", o.maxHz, "highest frequency")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 2000.0));
  r->add_option("--step-hz", o.stepHz, "frequency step")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 100.0));
  r->add_option("--out", o.out, "write CSV to this file instead of stdout");
  return r;
}

/// `receptance`: the four models' vertical and lateral receptances from 0 to maxHz.
void writeReceptances(std::ostream& os, double maxHz, double stepHz) {
  const SlabTrackParams tp;
  const MovingTrackSection sec = MovingTrackSection::fit(tp);
  const DiscreteSupportTrack fe(tp);
  os << "f_hz";
  for (const char* dir : {"vertical", "lateral"}) {
    for (const char* model : {"continuous", "fe_midspan", "fe_over_fastener", "section"}) {
      os << ',' << dir << '_' << model << "_abs_m_per_n," << dir << '_' << model << "_phase_deg";
    }
  }
  os << '\n';
  const double pi = std::acos(-1.0);
  char buf[64];
  for (double f = 0.0; f <= maxHz + 1e-9; f += stepHz) {
    const double w = 2.0 * pi * f;
    std::snprintf(buf, sizeof buf, "%.3f", f);
    os << buf;
    using LP = DiscreteSupportTrack::LoadPoint;
    const std::complex<double> v[8] = {
        TrackReceptance::vertical(tp, w), fe.vertical(w, LP::MidSpan),
        fe.vertical(w, LP::OverFastener), sec.verticalReceptance(w),
        TrackReceptance::lateral(tp, w),  fe.lateral(w, LP::MidSpan),
        fe.lateral(w, LP::OverFastener),  sec.lateralReceptance(w)};
    for (const auto& a : v) {
      std::snprintf(buf, sizeof buf, ",%.6e,%.3f", std::abs(a), std::arg(a) * 180.0 / pi);
      os << buf;
    }
    os << '\n';
  }
}

/// `psd`: Welch PSD of the sample in `file` beside the target spectrum.
void writePsd(std::ostream& os, const std::string& file, double segment_m,
              const IrregularitySpectrum& spec) {
  const IrregularitySample s = IrregularityCsv::read(file);
  if (!(segment_m > 0.0)) throw std::invalid_argument("--segment-m must be > 0");
  const int seg = static_cast<int>(std::lround(segment_m / s.dx_m));
  if (seg < 8 || static_cast<std::size_t>(seg) > s.size()) {
    throw std::invalid_argument("--segment-m: " + std::to_string(segment_m) + " m gives " +
                                std::to_string(seg) + " samples; need 8 … the record length (" +
                                std::to_string(s.size()) + " samples)");
  }
  PsdEstimate e[4];
  for (Component c : kComponents) {
    e[static_cast<int>(c)] = WelchPsd::estimate(s.of(c), s.dx_m, seg);
  }
  os << "f_per_m,wavelength_m";
  for (Component c : kComponents) {
    os << ',' << componentName(c) << "_psd_m2_per_inv_m," << componentName(c)
       << "_target_m2_per_inv_m";
  }
  os << '\n';
  char buf[64];
  for (std::size_t k = 1; k < e[0].f_per_m.size(); ++k) {
    const double f = e[0].f_per_m[k];
    std::snprintf(buf, sizeof buf, "%.6e,%.6e", f, 1.0 / f);
    os << buf;
    for (Component c : kComponents) {
      std::snprintf(buf, sizeof buf, ",%.6e,%.6e", e[static_cast<int>(c)].psd[k], spec.psd(c, f));
      os << buf;
    }
    os << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"railcosim-track: track irregularity samples and their PSD"};
  app.require_subcommand(1);
  TrackToolOptions o;
  CLI::App* g = addGenerate(app, o);
  addPsd(app, o);
  CLI::App* r = addReceptance(app, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    std::ofstream of;
    if (!o.out.empty()) {
      of.open(o.out);
      if (!of) throw std::invalid_argument("--out: cannot write '" + o.out + "'");
    }
    std::ostream& os = o.out.empty() ? std::cout : of;
    if (*r) {
      writeReceptances(os, o.maxHz, o.stepHz);
      return 0;
    }
    const auto spec = spectrumByName(o.spectrum);
    if (*g) {
      IrregularityCsv::write(IrregularityGenerator::generate(*spec, o.gp), os);
    } else {
      writePsd(os, o.file, o.segment_m, *spec);
    }
  } catch (const std::exception& e) {
    std::cerr << "railcosim-track: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
