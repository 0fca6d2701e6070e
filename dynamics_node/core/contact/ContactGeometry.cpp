#include "dynamics_node/core/contact/ContactGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynamics_node/core/contact/RootFinding.hpp"

namespace railcosim::dynamics::contact {
namespace {

double minClearance(const SideContacts& s) {
  return std::min(s.slot[0].clearance_mm, s.slot[1].clearance_mm);
}

int countPoints(const SideContacts& s, double tol) {
  const double m = minClearance(s);
  int n = 0;
  for (const auto& k : s.slot) {
    if (k.active && k.clearance_mm - m <= tol) ++n;
  }
  return std::max(n, 1);
}

}  // namespace

ContactGeometry::ContactGeometry(const profiles::Profile& leftWheel,
                                 const profiles::Profile& leftRail,
                                 const profiles::Profile& rightWheel,
                                 const profiles::Profile& rightRail,
                                 const WheelsetTrackParams& params)
    : p_(params), left_(leftWheel, leftRail, params), right_(rightWheel, rightRail, params) {}

RigidContact ContactGeometry::solveRigid(double y_mm) const {
  // Roll that equalises the two minimum gaps; the difference grows monotonically with roll
  // (positive roll lifts the left wheel and lowers the right one).
  auto f = [&](double roll) {
    return minClearance(left(y_mm, roll)) - minClearance(right(y_mm, roll));
  };
  double lo = -0.01, hi = 0.01;
  double flo = f(lo), fhi = f(hi);
  for (int i = 0; i < 6 && flo * fhi > 0.0; ++i) {
    lo *= 2.0, hi *= 2.0;
    flo = f(lo), fhi = f(hi);
  }
  if (!std::isfinite(flo) || !std::isfinite(fhi) || flo * fhi > 0.0) {
    throw std::runtime_error(
        "contact geometry: no rigid contact found at y = " + std::to_string(y_mm) +
        " mm (wheel off the rail? check gauge, flange-back and y range)");
  }
  RigidContact rc;
  rc.y_mm = y_mm;
  rc.roll_rad = brentRoot(f, lo, hi, flo, fhi, 1e-13);
  rc.left = left(y_mm, rc.roll_rad);
  rc.right = right(y_mm, rc.roll_rad);
  rc.primaryLeft = rc.left.primary();
  rc.primaryRight = rc.right.primary();
  rc.dz_mm = -0.5 * (minClearance(rc.left) + minClearance(rc.right));
  rc.pointsLeft = countPoints(rc.left, p_.twoPointTolerance_mm);
  rc.pointsRight = countPoints(rc.right, p_.twoPointTolerance_mm);
  return rc;
}

double ContactGeometry::equivalentConicity(double amplitude_mm, int samples) const {
  if (!(amplitude_mm > 0.0)) throw std::invalid_argument("conicity amplitude must be > 0 mm");
  if (samples < 8) throw std::invalid_argument("conicity needs at least 8 samples");
  // Over θ ∈ (−π/2, π/2) each value of ŷ sinθ occurs once; the other half period repeats it.
  double sum = 0.0;
  const double dth = M_PI / samples;
  for (int i = 0; i < samples; ++i) {
    const double th = -0.5 * M_PI + (i + 0.5) * dth;
    sum += solveRigid(amplitude_mm * std::sin(th)).deltaR_mm() * std::sin(th) * dth;
  }
  return 2.0 * sum / (2.0 * M_PI * amplitude_mm);
}

}  // namespace railcosim::dynamics::contact
