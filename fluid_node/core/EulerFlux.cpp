#include "fluid_node/core/EulerFlux.hpp"

#include <algorithm>
#include <cmath>

namespace railcosim::fluid::core {
namespace {

double totalEnergy(const Primitive& w, double gamma) {
  return w.p / (gamma - 1.0) + 0.5 * w.rho * w.u * w.u;
}

/// Star-region flux F*_K = F_K + S_K (U*_K − U_K) (Toro eq. 10.38–10.39).
Flux starFlux(const Primitive& w, double e, double sk, double sm, const Flux& fk) {
  const double factor = (sk - w.u) / (sk - sm);
  const double rhoStar = w.rho * factor;
  const double momStar = rhoStar * sm;
  // E* = factor·(E + ρ (S_M − u)(S_M + p/(ρ(S_K − u)))): equals E exactly when S_M = u.
  const double eStar = factor * (e + w.rho * (sm - w.u) * (sm + w.p / (w.rho * (sk - w.u))));
  return {fk.mass + sk * (rhoStar - w.rho), fk.momentum + sk * (momStar - w.rho * w.u),
          fk.energy + sk * (eStar - e)};
}

}  // namespace

Flux physicalFlux(const Primitive& w, double gamma) {
  const double e = totalEnergy(w, gamma);
  return {w.rho * w.u, w.rho * w.u * w.u + w.p, (e + w.p) * w.u};
}

Flux hllcFlux(const Primitive& l, const Primitive& r, double gamma) {
  const double cl = std::sqrt(gamma * l.p / l.rho);
  const double cr = std::sqrt(gamma * r.p / r.rho);
  const double sl = std::min(l.u - cl, r.u - cr);
  const double sr = std::max(l.u + cl, r.u + cr);
  const Flux fl = physicalFlux(l, gamma);
  if (sl >= 0.0) return fl;
  const Flux fr = physicalFlux(r, gamma);
  if (sr <= 0.0) return fr;
  const double ml = l.rho * (sl - l.u);
  const double mr = r.rho * (sr - r.u);
  const double sm = (r.p - l.p + ml * l.u - mr * r.u) / (ml - mr);
  if (sm >= 0.0) return starFlux(l, totalEnergy(l, gamma), sl, sm, fl);
  return starFlux(r, totalEnergy(r, gamma), sr, sm, fr);
}

double wallPressure(const Primitive& w, double gamma) {
  // Mirror state: S_M = 0, p* = p + ρ (S_L − u)(0 − u) with S_L = −|u| − c.
  const double c = std::sqrt(gamma * w.p / w.rho);
  const double sl = -std::fabs(w.u) - c;
  return w.p + w.rho * (sl - w.u) * (-w.u);
}

}  // namespace railcosim::fluid::core
