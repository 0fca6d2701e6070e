#include "dynamics_node/core/contact/HertzContact.hpp"

#include <cmath>
#include <stdexcept>

#include "dynamics_node/core/contact/RootFinding.hpp"

namespace railcosim::dynamics::contact {
namespace {

// Below this eccentricity the series K − E = π e²/4 (1 + 3e²/8 + …) replaces the difference.
constexpr double kSmallE = 1e-3;

struct Integrals {
  double K, E, KmE_over_e2;  // K(e), E(e), (K − E)/e²
};

Integrals integrals(double e) {
  const double e2 = e * e;
  if (e < kSmallE) {
    const double K = 0.5 * M_PI * (1.0 + e2 / 4.0 + 9.0 * e2 * e2 / 64.0);
    const double E = 0.5 * M_PI * (1.0 - e2 / 4.0 - 3.0 * e2 * e2 / 64.0);
    return {K, E, 0.25 * M_PI * (1.0 + 3.0 * e2 / 8.0)};
  }
  const double K = std::comp_ellint_1(e);
  const double E = std::comp_ellint_2(e);
  return {K, E, (K - E) / e2};
}

}  // namespace

double HertzContact::curvatureRatioFromAxisRatio(double k) {
  if (!(k > 0.0 && k <= 1.0)) throw std::invalid_argument("Hertz axis ratio must be in (0, 1]");
  const double e = std::sqrt(std::fmax(0.0, 1.0 - k * k));
  const auto I = integrals(e);
  // ((1/k²) E − K) / (K − E); both numerator and denominator scale with e² for small e.
  const double e2 = e * e;
  if (e < kSmallE) return 1.0 + 0.75 * e2;  // series of both integrals to O(e⁴)
  return (I.E / (k * k) - I.K) / (I.KmE_over_e2 * e2);
}

double HertzContact::axisRatioFromCurvatureRatio(double ratio) {
  if (!(ratio >= 1.0)) throw std::invalid_argument("Hertz curvature ratio must be >= 1");
  if (ratio < 1.0 + 1e-9) return 1.0;
  // Solve in t = ln k: the ratio falls monotonically with k.
  auto f = [&](double t) {
    return std::log(curvatureRatioFromAxisRatio(std::exp(t))) - std::log(ratio);
  };
  double lo = -1.0, hi = 0.0;
  double flo = f(lo);
  while (flo < 0.0 && lo > -40.0) {
    lo *= 2.0;
    flo = f(lo);
  }
  const double fhi = f(hi);
  return std::exp(brentRoot(f, lo, hi, flo, fhi, 1e-14, 200));
}

HertzConstants HertzContact::constants(double A, double B, double Estar) {
  if (!(A > 0.0 && B > 0.0) || !std::isfinite(A) || !std::isfinite(B)) {
    throw std::invalid_argument("Hertz: curvature sums A and B must be positive and finite");
  }
  if (!(Estar > 0.0)) throw std::invalid_argument("Hertz: contact modulus must be positive");
  const double Amin = std::fmin(A, B), Bmax = std::fmax(A, B);
  const double k = axisRatioFromCurvatureRatio(Bmax / Amin);
  const double e = std::sqrt(std::fmax(0.0, 1.0 - k * k));
  const auto I = integrals(e);
  // Per unit load: major³ = 3 (K − E)/e² / (2π E* A').
  const double major = std::cbrt(3.0 * I.KmE_over_e2 / (2.0 * M_PI * Estar * Amin));
  const double minor = k * major;
  HertzConstants c;
  // The major axis lies along the direction of the smaller curvature sum.
  c.aCoef = (A <= B) ? major : minor;
  c.bCoef = (A <= B) ? minor : major;
  c.deltaCoef = 3.0 * I.K / (2.0 * M_PI * major * Estar);
  c.stiffness = std::pow(c.deltaCoef, -1.5);
  return c;
}

HertzEllipse HertzContact::solve(double A, double B, double N, double Estar) {
  if (!(N >= 0.0)) throw std::invalid_argument("Hertz: normal load must be >= 0");
  const auto c = constants(A, B, Estar);
  const double n13 = std::cbrt(N);
  HertzEllipse h;
  h.a_m = c.aCoef * n13;
  h.b_m = c.bCoef * n13;
  h.delta_m = c.deltaCoef * n13 * n13;
  h.p0_Pa = N > 0.0 ? 3.0 * N / (2.0 * M_PI * h.a_m * h.b_m) : 0.0;
  return h;
}

}  // namespace railcosim::dynamics::contact
