#pragma once

#include <cstdint>

#include "dynamics_node/core/track/IrregularitySample.hpp"
#include "dynamics_node/core/track/IrregularitySpectrum.hpp"

namespace railcosim::dynamics::track {

/// What to generate; validate() names the offending field.
struct GenerationParams {
  double length_m = 10000.0;
  double dx_m = 0.25;
  std::uint64_t seed = 1;
  double lambdaMin_m = 1.0;    ///< shortest wavelength kept
  double lambdaMax_m = 120.0;  ///< longest wavelength kept
  void validate() const;
};

/// Reproducible irregularity samples from a spectrum by harmonic superposition with random
/// phases (Shinozuka & Jan 1972), evaluated with an inverse real FFT (FFTW):
///   z(x) = Σ_k √(2 S(f_k) Δf) cos(2π f_k x + θ_k),  f_k = k/(n dx), Δf = 1/(n dx),
/// for f_k inside [1/λmax, 1/λmin], with θ_k uniform in [0, 2π) from a 64-bit Mersenne twister
/// seeded per component (seed, component), so equal seeds give bit-equal samples on every
/// platform. Amplitudes are deterministic, so the sample variance is Σ S(f_k) Δf exactly.
/// Slopes come from the same spectrum times i2πf_k (exact derivatives of the sample).
class IrregularityGenerator {
 public:
  static IrregularitySample generate(const IrregularitySpectrum& spectrum,
                                     const GenerationParams& params);
};

}  // namespace railcosim::dynamics::track
