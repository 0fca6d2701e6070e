#include "fluid_node/core/PortalEntryGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railcosim::fluid::core {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Kernel support in tunnel radii: at 6R from its image point the portal's ∂φ*/∂z differs from
/// its limits 0 and 1 by R²/(4z²) < 0.7 %.
constexpr double kSupportRadii = 6.0;
/// Fade length in tunnel radii: the reshaping of the nose (a change of the first moment of its
/// area, ½·Var(K)·A_tr) then sends waves below 1 % of the entry wave (TunnelWaveTest).
constexpr double kFadeRadii = 10.0;

double smoothstep(double eta) {
  const double e = std::min(1.0, std::max(0.0, eta));
  return e * e * (3.0 - 2.0 * e);
}
double smoothstepSlope(double eta) {
  return eta <= 0.0 || eta >= 1.0 ? 0.0 : 6.0 * eta * (1.0 - eta);
}
/// ∫_0^η σ.
double smoothstepIntegral(double eta) {
  const double e = std::min(1.0, std::max(0.0, eta));
  return e * e * e * (1.0 - 0.5 * e) + std::max(0.0, eta - 1.0);
}

}  // namespace

double PortalEntryGeometry::lead_m(double tunnelArea) {
  return kSupportRadii * std::sqrt(tunnelArea / kPi);
}

double PortalEntryGeometry::potentialSlope(double z, double radius) {
  return 0.5 * (1.0 + z / std::sqrt(z * z + radius * radius));
}

PortalEntryGeometry::PortalEntryGeometry(const TrainSpec& train, double tunnelArea,
                                         double tunnelLength)
    : area_m2_(train.area_m2),
      perimeter_m_(train.perimeter_m),
      train_length_m_(train.length_m()),
      radius_(std::sqrt(tunnelArea / kPi)),
      support_(lead_m(tunnelArea)),
      full_(std::max(train.nose_length_m, train.tail_length_m) + support_),
      fade_(kFadeRadii * radius_),
      tunnel_length_m_(tunnelLength) {
  if (!(train.nose_length_m > 0.0 && train.tail_length_m > 0.0 && tunnelArea > 0.0)) {
    throw std::invalid_argument("PortalEntryGeometry: nose, tail and tunnel area must be positive");
  }
  nose_ = tabulate(0.0, train.nose_length_m);
  tail_ = tabulate(train_length_m_ - train.tail_length_m, train.tail_length_m);
}

double PortalEntryGeometry::kernelCdf(double z) const {
  if (z <= -support_) return 0.0;
  if (z >= support_) return 1.0;
  const double lo = potentialSlope(-support_, radius_);
  const double hi = potentialSlope(support_, radius_);
  return (potentialSlope(z, radius_) - lo) / (hi - lo);
}

PortalEntryGeometry::Rise PortalEntryGeometry::tabulate(double start, double length) const {
  // (F ⋆ K)(s) = ∫ F'(u) C(s − u) du, C the kernel's CDF; composite 4-point Gauss–Legendre.
  static const double xg[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                               0.8611363115940526};
  static const double wg[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                               0.3478548451374538};
  constexpr int kPanels = 32;
  Rise r;
  r.start = start;
  r.length = length;
  r.t0 = start - support_;
  const double span = length + 2.0 * support_;
  const auto n = static_cast<std::size_t>(std::ceil(span / std::min(0.01, length / 100.0))) + 1;
  r.h = span / static_cast<double>(n - 1);
  r.value.resize(n);
  r.integral.resize(n);
  const double panel = length / kPanels;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = r.t0 + r.h * static_cast<double>(k);
    double g = 0.0;
    for (int p = 0; p < kPanels; ++p) {
      const double mid = start + (p + 0.5) * panel;
      for (int q = 0; q < 4; ++q) {
        const double u = mid + 0.5 * panel * xg[q];
        g +=
            0.5 * panel * wg[q] * smoothstepSlope((u - start) / length) / length * kernelCdf(s - u);
      }
    }
    r.value[k] = std::min(1.0, std::max(0.0, g));
  }
  r.value.front() = 0.0;
  r.value.back() = 1.0;
  r.integral[0] = 0.0;
  for (std::size_t k = 1; k < n; ++k)
    r.integral[k] = r.integral[k - 1] + 0.5 * r.h * (r.value[k - 1] + r.value[k]);
  return r;
}

double PortalEntryGeometry::Rise::plain(double s) const {
  return smoothstep((s - start) / length);
}

double PortalEntryGeometry::Rise::plainIntegral(double s) const {
  return length * smoothstepIntegral((s - start) / length);
}

double PortalEntryGeometry::Rise::smeared(double s) const {
  const double r = (s - t0) / h;
  if (r <= 0.0) return 0.0;
  const auto last = value.size() - 1;
  if (r >= static_cast<double>(last)) return 1.0;
  const auto k = static_cast<std::size_t>(r);
  const double f = r - static_cast<double>(k);
  return (1.0 - f) * value[k] + f * value[k + 1];
}

double PortalEntryGeometry::Rise::smearedIntegral(double s) const {
  const double r = (s - t0) / h;
  if (r <= 0.0) return 0.0;
  const auto last = value.size() - 1;
  if (r >= static_cast<double>(last)) return integral[last] + (s - (t0 + h * last));
  const auto k = static_cast<std::size_t>(r);
  const double f = r - static_cast<double>(k);
  // Exact integral of the linear interpolant over [s_k, s].
  return integral[k] + h * f * (value[k] + 0.5 * f * (value[k + 1] - value[k]));
}

void PortalEntryGeometry::factor(double d, double* lambda, double* slope) const {
  const double eta = (d - full_) / fade_;
  *lambda = 1.0 - smoothstep(eta);
  *slope = -smoothstepSlope(eta) / fade_;
}

PortalEntryGeometry::Blend PortalEntryGeometry::blend(double noseX, double speed) const {
  Blend b;
  const double tailX = noseX - train_length_m_;
  double slope = 0.0;
  // Distance of each end from its nearest portal, and its rate (±U).
  const bool noseNearEntry = noseX < tunnel_length_m_ - noseX;
  factor(noseNearEntry ? noseX : tunnel_length_m_ - noseX, &b.nose, &slope);
  b.nose_rate = slope * (noseNearEntry ? speed : -speed);
  const bool tailNearEntry = tailX < tunnel_length_m_ - tailX;
  factor(tailNearEntry ? tailX : tunnel_length_m_ - tailX, &b.tail, &slope);
  b.tail_rate = slope * (tailNearEntry ? speed : -speed);
  return b;
}

double PortalEntryGeometry::noseFraction(double s, const Blend& b) const {
  const double f = nose_.plain(s);
  return f + b.nose * (nose_.smeared(s) - f);
}

double PortalEntryGeometry::tailFraction(double s, const Blend& b) const {
  const double f = tail_.plain(s);
  return f + b.tail * (tail_.smeared(s) - f);
}

double PortalEntryGeometry::area(double s, const Blend& b) const {
  return std::max(0.0, area_m2_ * (noseFraction(s, b) - tailFraction(s, b)));
}

double PortalEntryGeometry::cumulativeVolume(double s, const Blend& b) const {
  const double fn = nose_.plainIntegral(s), ft = tail_.plainIntegral(s);
  const double nose = fn + b.nose * (nose_.smearedIntegral(s) - fn);
  const double tail = ft + b.tail * (tail_.smearedIntegral(s) - ft);
  return area_m2_ * (nose - tail);
}

double PortalEntryGeometry::reshapeRate(double s, const Blend& b) const {
  const double dn = nose_.smearedIntegral(s) - nose_.plainIntegral(s);
  const double dt = tail_.smearedIntegral(s) - tail_.plainIntegral(s);
  return area_m2_ * (b.nose_rate * dn - b.tail_rate * dt);
}

double PortalEntryGeometry::perimeter(double s, const Blend& b) const {
  const double a = area(s, b);
  return a <= 0.0 ? 0.0 : perimeter_m_ * std::sqrt(a / area_m2_);
}

}  // namespace railcosim::fluid::core
