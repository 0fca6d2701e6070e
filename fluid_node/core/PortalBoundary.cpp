#include "fluid_node/core/PortalBoundary.hpp"

#include <cmath>

namespace railcosim::fluid::core {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kNewtonIterations = 30;
}  // namespace

PortalBoundary::PortalBoundary(const PortalSpec& portal, const Atmosphere& atm,
                               double tunnelArea_m2)
    : gamma_(atm.gamma),
      pAtm_(atm.pressure_pa),
      cAtm_(std::sqrt(atm.gamma * atm.pressure_pa / atm.density())),
      zeta_(portal.entry_loss_coefficient),
      radiation_(portal.radiation),
      impedance_(0.0),
      tau_s_(0.0) {
  // Z(ω) = ρc·iωτ₁/(1 + iωτ₂), τ₁ = δ/c = k·a/c, τ₂ = a/(4k·c): low-frequency limit
  // ρc(iωδ/c + (ka)²/4), the unflanged pipe's end correction and radiation resistance (Levine &
  // Schwinger 1948); in the state form p − p_atm = ρc(τ₁/τ₂)(q − φ), τ₂ dφ/dt = q − φ.
  const double k = portal.end_correction_factor;
  if (portal.radiation && k > 0.0) {
    const double a = std::sqrt(tunnelArea_m2 / kPi);
    impedance_ = atm.density() * atm.soundSpeed() * 4.0 * k * k;
    tau_s_ = a / (4.0 * k * atm.soundSpeed());
  }
  radiation_ = impedance_ > 0.0;
}

double PortalBoundary::phiRate(double v, double phi) const {
  return radiation_ && tau_s_ > 0.0 ? (v - phi) / tau_s_ : 0.0;
}

double PortalBoundary::outflowResidual(double v, const Primitive& in, double cIn, double phi,
                                       double* dRdv, Primitive* face) const {
  // Radiation driven by the net volume flux per tunnel area q = s·v + q_train (see the header).
  const double q = airFraction_ * v + trainFlux_;
  const double g = gamma_;
  const double cb = cIn + 0.5 * (g - 1.0) * (in.u - v);  // = (γ−1)/2 (J − v), exact at v = u
  const double pb = in.p * std::pow(cb / cIn, 2.0 * g / (g - 1.0));
  *dRdv = -g * pb / cb - impedance_ * airFraction_;
  *face = {g * pb / (cb * cb), v, pb};
  return pb - pAtm_ - impedance_ * (q - phi);
}

double PortalBoundary::inflowResidual(double v, const Primitive& in, double cIn, double phi,
                                      double* dRdv, Primitive* face) const {
  const double g = gamma_;
  const double cb = cIn + 0.5 * (g - 1.0) * (in.u - v);  // = (γ−1)/2 (J − v)
  const double pExt = pAtm_ + impedance_ * (airFraction_ * v + trainFlux_ - phi);
  const double expo = (g - 1.0) / g;
  const double cExt2 = cAtm_ * cAtm_ * std::pow(pExt / pAtm_, expo);
  // Static pressure: isentropic from the outside stagnation state, minus the entry loss.
  const double pIsen = pExt * std::pow(cb * cb / cExt2, 1.0 / expo);
  const double pb = pIsen / (1.0 + zeta_ * g * v * v / (2.0 * cb * cb));
  *dRdv = (g - 1.0) * (v - cb) - cExt2 * expo * impedance_ * airFraction_ / pExt;
  *face = {g * pb / (cb * cb), v, pb};
  return cb * cb + 0.5 * (g - 1.0) * v * v - cExt2;
}

Primitive PortalBoundary::faceState(const Primitive& in, double phi, double airFraction,
                                    double trainFlux_m_s) const {
  airFraction_ = airFraction;
  trainFlux_ = trainFlux_m_s;
  const double g = gamma_;
  const double cIn = std::sqrt(g * in.p / in.rho);
  Primitive face;
  double d = 0.0;
  // Outflow residual decreases with v: a root at v ≥ 0 exists iff R(0) ≥ 0.
  if (outflowResidual(0.0, in, cIn, phi, &d, &face) > 0.0) {
    if (impedance_ == 0.0) {
      // Pressure-release end: closed form p_b = p_atm.
      const double cb = cIn * std::pow(pAtm_ / in.p, (g - 1.0) / (2.0 * g));
      const double v = in.u + 2.0 * (cIn - cb) / (g - 1.0);
      return {g * pAtm_ / (cb * cb), v, pAtm_};
    }
    double v = std::max(in.u, 0.0);
    for (int k = 0; k < kNewtonIterations; ++k) {
      const double r = outflowResidual(v, in, cIn, phi, &d, &face);
      const double step = r / d;
      v = std::max(0.0, v - step);
      if (std::fabs(step) < 1e-13 * cIn) break;
    }
    outflowResidual(v, in, cIn, phi, &d, &face);
    return face;
  }
  // Inflow residual decreases with v: a root at v < 0 exists iff R(0) < 0.
  if (inflowResidual(0.0, in, cIn, phi, &d, &face) < 0.0) {
    double v = std::min(in.u, 0.0);
    for (int k = 0; k < kNewtonIterations; ++k) {
      const double r = inflowResidual(v, in, cIn, phi, &d, &face);
      const double step = r / d;
      v = std::min(0.0, v - step);
      if (std::fabs(step) < 1e-13 * cIn) break;
    }
    inflowResidual(v, in, cIn, phi, &d, &face);
    return face;
  }
  // Interior entropy differs from the atmosphere's and neither branch has a root: no flow.
  const double cb = cIn + 0.5 * (g - 1.0) * in.u;
  const double pb = pAtm_ + impedance_ * (trainFlux_ - phi);
  return {g * pb / (cb * cb), 0.0, pb};
}

}  // namespace railcosim::fluid::core
