#include "dynamics_node/core/contact/WheelRailSide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "dynamics_node/core/contact/RootFinding.hpp"

namespace railcosim::dynamics::contact {
namespace {

constexpr double kNoContact = std::numeric_limits<double>::infinity();

// Z of the rail surface point with inclined-frame coordinate u, and the gauge-side solve.
double findGaugeU(const profiles::Profile& rail, double ct, double st, double depth) {
  // Highest point of the inclined rail (Z = u sinθ + h cosθ).
  double uTop = 0.0, zTop = -1e9;
  for (double u = rail.sMin_mm(); u <= rail.sMax_mm(); u += 0.01) {
    const double z = u * st + rail.evaluate(u).z_mm * ct;
    if (z > zTop) zTop = z, uTop = u;
  }
  const double target = zTop - depth;
  // Gauge side is u < uTop (towards the track centre); Z rises monotonically towards uTop.
  auto f = [&](double u) { return u * st + rail.evaluate(u).z_mm * ct - target; };
  const double lo = rail.sMin_mm(), hi = uTop;
  const double flo = f(lo), fhi = f(hi);
  if (flo > 0.0 || fhi < 0.0) {
    throw std::invalid_argument("rail profile '" + rail.name() +
                                "' does not reach the gauge measuring depth on its gauge side");
  }
  const double u = brentRoot(f, lo, hi, flo, fhi, 1e-12);
  return u * ct - rail.evaluate(u).z_mm * st;  // Y of the gauge point relative to the origin
}

}  // namespace

WheelRailSide::WheelRailSide(const profiles::Profile& wheel, const profiles::Profile& rail,
                             const WheelsetTrackParams& params)
    : wheel_(wheel), rail_(rail), p_(params) {
  p_.validate();
  ct_ = std::cos(p_.inclination_rad);
  st_ = std::sin(p_.inclination_rad);
  const double gaugeY = findGaugeU(rail_, ct_, st_, p_.gaugeDepth_mm);
  railY_ = 0.5 * p_.gauge_mm - gaugeY;
  sMin_ = std::max(wheel_.sMin_mm(), p_.wheelSearchMin_mm);
  sMax_ = wheel_.sMax_mm();
}

// Vertical gap at wheel coordinate s for lateral displacement yOut and roll (c = cos, sn = sin).
WheelRailSide::GapSample WheelRailSide::gap(double s, double yOut, double c, double sn,
                                            double uGuess) const {
  GapSample out;
  const auto w = wheel_.evaluate(s);
  const double yw = p_.tapingHalfSpan_mm() + s;  // wheel point relative to the wheelset centre
  const double rw = p_.r0_mm + w.z_mm;
  const double py = yOut + yw * c + rw * sn;
  const double pz = p_.r0_mm + yw * sn - rw * c;
  const double dpy = c + w.dz * sn;
  const double dpz = sn - w.dz * c;
  // Rail point with the same Y: Newton on Q_y(u) = Yr + u cosθ − h(u) sinθ.
  double u = uGuess;
  profiles::ProfilePoint r{};
  for (int it = 0; it < 30; ++it) {
    if (u < rail_.sMin_mm() || u > rail_.sMax_mm()) return out;
    r = rail_.evaluate(u);
    const double qy = railY_ + u * ct_ - r.z_mm * st_;
    const double dqy = ct_ - r.dz * st_;
    const double du = (py - qy) / dqy;
    u += du;
    if (std::fabs(du) < 1e-13) break;
  }
  if (u < rail_.sMin_mm() || u > rail_.sMax_mm()) return out;
  r = rail_.evaluate(u);
  const double qz = u * st_ + r.z_mm * ct_;
  const double dqy = ct_ - r.dz * st_;
  const double dqz = st_ + r.dz * ct_;
  out.valid = true;
  out.u = u;
  out.g = pz - qz;
  out.dg = dpz - dqz * dpy / dqy;
  return out;
}

SideContact WheelRailSide::describe(double s, double u, double c, double sn, double g,
                                    bool active) const {
  SideContact k;
  const auto w = wheel_.evaluate(s);
  const auto r = rail_.evaluate(u);
  const double yw = p_.tapingHalfSpan_mm() + s;
  const double rw = p_.r0_mm + w.z_mm;
  k.active = active;
  k.clearance_mm = g;
  k.sWheel_mm = s;
  k.sRail_mm = u;
  k.yContact_mm = yw * c + rw * sn;
  k.zContact_mm = yw * sn - rw * c;
  // Rail tangent in the track frame; at a refined minimum it is parallel to the wheel tangent.
  const double dqy = ct_ - r.dz * st_;
  const double dqz = st_ + r.dz * ct_;
  k.gamma_rad = std::atan2(dqz, dqy);
  k.radius_mm = rw;
  const double wn = std::sqrt(1.0 + w.dz * w.dz);
  const double rn = std::sqrt(1.0 + r.dz * r.dz);
  // Wheel bottom surface is Z = −(r0 + F): convex towards the rail when −F'' > 0.
  k.wheelCurvLat_1pmm = -w.d2z_mm / (wn * wn * wn);
  k.railCurvLat_1pmm = -r.d2z_mm / (rn * rn * rn);
  // Circumferential normal curvature of a surface of revolution (Meusnier): cos(ψ)/r.
  k.wheelCurvLong_1pmm = 1.0 / (rw * wn);
  return k;
}

SideContacts WheelRailSide::contacts(double yOut, double roll) const {
  const double c = std::cos(roll), sn = std::sin(roll);
  const double h = p_.searchStep_mm;
  const int n = static_cast<int>(std::floor((sMax_ - sMin_) / h)) + 1;

  struct Node {
    double s;
    GapSample g;
  };
  // Small fixed-size scratch on the stack would need a bound on n; the table build is not the
  // hot path, so a vector is fine here.
  std::vector<Node> nodes(static_cast<std::size_t>(n));
  double uGuess = 0.0;
  bool haveGuess = false;
  for (int i = 0; i < n; ++i) {
    const double s = sMin_ + h * i;
    const double yw = p_.tapingHalfSpan_mm() + s;
    const double py = yOut + yw * c + (p_.r0_mm + wheel_.evaluate(s).z_mm) * sn;
    const double guess = haveGuess ? uGuess : (py - railY_);
    auto& nd = nodes[static_cast<std::size_t>(i)];
    nd.s = s;
    nd.g = gap(s, yOut, c, sn, guess);
    if (nd.g.valid) {
      uGuess = nd.g.u;
      haveGuess = true;
    } else {
      haveGuess = false;
    }
  }

  SideContacts out;
  bool found[2] = {false, false};
  double bestRestricted[2] = {kNoContact, kNoContact};
  int restrictedIdx[2] = {-1, -1};
  for (int i = 0; i < n; ++i) {
    const auto& nd = nodes[static_cast<std::size_t>(i)];
    if (!nd.g.valid) continue;
    const int slot = nd.s < p_.flangeSplit_mm ? 1 : 0;
    if (nd.g.g < bestRestricted[slot]) bestRestricted[slot] = nd.g.g, restrictedIdx[slot] = i;
    // Interior local minimum of the sampled gap, both neighbours valid and in the same slot.
    if (i == 0 || i + 1 >= n) continue;
    const auto& a = nodes[static_cast<std::size_t>(i - 1)];
    const auto& b = nodes[static_cast<std::size_t>(i + 1)];
    if (!a.g.valid || !b.g.valid) continue;
    if (!(nd.g.g <= a.g.g && nd.g.g < b.g.g)) continue;
    // Refine on dg/dS = 0 inside [s−h, s+h].
    double sStar = nd.s;
    if (a.g.dg < 0.0 && b.g.dg > 0.0) {
      double lastU = nd.g.u;
      auto dg = [&](double s) {
        const auto gs = gap(s, yOut, c, sn, lastU);
        if (gs.valid) lastU = gs.u;
        return gs.valid ? gs.dg : 0.0;
      };
      sStar = brentRoot(dg, a.s, b.s, a.g.dg, b.g.dg, 1e-11);
    }
    const auto gs = gap(sStar, yOut, c, sn, nd.g.u);
    if (!gs.valid) continue;
    const int refinedSlot = sStar < p_.flangeSplit_mm ? 1 : 0;
    if (!found[refinedSlot] || gs.g < out.slot[refinedSlot].clearance_mm) {
      out.slot[refinedSlot] = describe(sStar, gs.u, c, sn, gs.g, true);
      found[refinedSlot] = true;
    }
  }
  for (int k = 0; k < 2; ++k) {
    if (found[k]) continue;
    if (restrictedIdx[k] < 0) {
      out.slot[k].active = false;
      out.slot[k].clearance_mm = kNoContact;
      continue;
    }
    const auto& nd = nodes[static_cast<std::size_t>(restrictedIdx[k])];
    out.slot[k] = describe(nd.s, nd.g.u, c, sn, nd.g.g, false);
  }
  return out;
}

}  // namespace railcosim::dynamics::contact
