#include "dynamics_node/core/track/IrregularityGenerator.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "dynamics_node/core/track/FftwPlan.hpp"

namespace railcosim::dynamics::track {

void GenerationParams::validate() const {
  auto fail = [](const std::string& m) { throw std::invalid_argument(m); };
  if (!(dx_m > 0.0) || !std::isfinite(dx_m)) fail("dx-m must be > 0");
  if (!(length_m > 0.0) || !std::isfinite(length_m)) fail("length-m must be > 0");
  if (length_m / dx_m > 67108864.0) fail("length-m / dx-m must not exceed 2^26 samples");
  if (!(lambdaMin_m > 0.0)) fail("lambda-min-m must be > 0");
  if (!(lambdaMax_m > lambdaMin_m)) fail("lambda-max-m must be greater than lambda-min-m");
  if (lambdaMin_m < 2.0 * dx_m) {
    fail("lambda-min-m must be at least 2 x dx-m (Nyquist); got lambda-min-m " +
         std::to_string(lambdaMin_m) + ", dx-m " + std::to_string(dx_m));
  }
  if (lambdaMax_m > length_m) fail("lambda-max-m must not exceed length-m");
}

IrregularitySample IrregularityGenerator::generate(const IrregularitySpectrum& spectrum,
                                                   const GenerationParams& p) {
  p.validate();
  std::size_t n = static_cast<std::size_t>(std::llround(p.length_m / p.dx_m));
  if (n % 2) ++n;  // even size keeps the Nyquist bin simple
  const double period = static_cast<double>(n) * p.dx_m;
  const double df = 1.0 / period;
  const double fmin = 1.0 / p.lambdaMax_m, fmax = 1.0 / p.lambdaMin_m;

  IrregularitySample out;
  out.x0_m = 0.0;
  out.dx_m = p.dx_m;
  out.periodic = true;
  FftwPlan plan(n, FftwPlan::Direction::ComplexToReal);
  for (Component c : kComponents) {
    const int ci = static_cast<int>(c);
    // One stream per component: (seed, component) → reproducible and independent phases.
    std::seed_seq seq{static_cast<std::uint32_t>(p.seed & 0xffffffffu),
                      static_cast<std::uint32_t>(p.seed >> 32), static_cast<std::uint32_t>(ci)};
    std::mt19937_64 rng(seq);
    std::vector<double> amp(n / 2 + 1, 0.0), phase(n / 2 + 1, 0.0);
    for (std::size_t k = 1; k < n / 2; ++k) {
      // 53 random bits → [0, 1): the same on every platform (unlike the std distributions).
      const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
      phase[k] = 2.0 * M_PI * u;
      const double f = static_cast<double>(k) * df;
      if (f >= fmin - 1e-12 * fmin && f <= fmax + 1e-12 * fmax) {
        amp[k] = std::sqrt(2.0 * spectrum.psd(c, f) * df);
      }
    }
    // c2r computes Σ X_k e^{+2πikn/N} over the full Hermitian spectrum: X_k = A_k/2 e^{iθ}.
    for (int pass = 0; pass < 2; ++pass) {
      fftw_complex* X = plan.spectrum();
      for (std::size_t k = 0; k <= n / 2; ++k) {
        const double a = 0.5 * amp[k];
        const double re = a * std::cos(phase[k]), im = a * std::sin(phase[k]);
        if (pass == 0) {
          X[k][0] = re, X[k][1] = im;
        } else {  // derivative: times i 2π f_k
          const double w = 2.0 * M_PI * static_cast<double>(k) * df;
          X[k][0] = -w * im, X[k][1] = w * re;
        }
      }
      plan.execute();
      auto& dst = pass == 0 ? out.value[static_cast<std::size_t>(ci)]
                            : out.slope[static_cast<std::size_t>(ci)];
      dst.assign(plan.real(), plan.real() + n);
    }
  }
  return out;
}

}  // namespace railcosim::dynamics::track
