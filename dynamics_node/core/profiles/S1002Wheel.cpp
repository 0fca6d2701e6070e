#include "dynamics_node/core/profiles/S1002Wheel.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace railcosim::dynamics::profiles {
namespace {

// Polynomial sum c[k] s^k with first and second derivatives (Horner).
template <std::size_t N>
ProfilePoint polynomial(const std::array<double, N>& c, double s, double sign) {
  double p = 0.0, dp = 0.0, d2p = 0.0;
  for (std::size_t k = N; k-- > 0;) {
    d2p = d2p * s + 2.0 * dp;
    dp = dp * s + p;
    p = p * s + c[k];
  }
  return {sign * p, sign * dp, sign * d2p};
}

// z = offset + sign * sqrt(R² − (s − s0)²).
ProfilePoint circle(double offset, double sign, double radius, double s0, double s) {
  const double w = s - s0;
  const double q2 = radius * radius - w * w;
  const double q = std::sqrt(q2 > 0.0 ? q2 : 0.0);
  const double qs = q > 1e-12 ? q : 1e-12;
  return {offset + sign * q, -sign * w / qs, -sign * radius * radius / (qs * qs * qs)};
}

// Section polynomials as published (references.md, "Wheel profile S1002").
constexpr std::array<double, 9> kB = {0.0,
                                      -3.358537058e-2,
                                      1.565681624e-3,
                                      -2.810427944e-5,
                                      5.844240864e-8,
                                      -1.562379023e-8,
                                      5.309217349e-15,
                                      -5.957839843e-12,
                                      2.646656573e-13};
constexpr std::array<double, 8> kC = {4.320221063e3,  1.038384026e3,  1.065501873e2,
                                      6.051367875,    2.054332446e-1, 4.169739389e-3,
                                      4.687195829e-5, 2.252755540e-7};

}  // namespace

ProfilePoint S1002Wheel::evaluateSection(char section, double s) {
  switch (section) {
    case 'A':
      return {1.364323640 - 0.066666667 * s, -0.066666667, 0.0};
    case 'B':
      return polynomial(kB, s, 1.0);
    case 'C':
      return polynomial(kC, s, -1.0);
    case 'D':
      return circle(16.446, -1.0, 13.0, -26.210665, s);
    case 'E':
      return {-93.576667419 - 2.747477419 * s, -2.747477419, 0.0};
    case 'F':
      return circle(8.834924130, 1.0, 20.0, -58.558326413, s);
    case 'G':
      return circle(16.0, 1.0, 12.0, -55.0, s);
    case 'H':
      return circle(9.519259302, 1.0, 20.5, -49.5, s);
    default:
      throw std::invalid_argument("S1002Wheel: unknown section (allowed A..H)");
  }
}

ProfilePoint S1002Wheel::evaluate(double s) const {
  assert(s >= sMin_mm() - 1e-9 && s <= sMax_mm() + 1e-9);
  if (s >= kSB) return evaluateSection('A', s);
  if (s >= kSC) return evaluateSection('B', s);
  if (s >= kSD) return evaluateSection('C', s);
  if (s >= kSE) return evaluateSection('D', s);
  if (s >= kSF) return evaluateSection('E', s);
  if (s >= kSG) return evaluateSection('F', s);
  if (s >= kSH) return evaluateSection('G', s);
  return evaluateSection('H', s);
}

}  // namespace railcosim::dynamics::profiles
