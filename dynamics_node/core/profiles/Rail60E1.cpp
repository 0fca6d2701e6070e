#include "dynamics_node/core/profiles/Rail60E1.hpp"

#include <cassert>
#include <cmath>

namespace railcosim::dynamics::profiles {
namespace {

constexpr double kR300 = 300.0;
constexpr double kR80 = 80.0;
constexpr double kR13 = 13.0;
constexpr double kFlankSlope = 20.0;  // 1:20 flank: |dz/ds| = 20
constexpr double kFlankDepth_mm = 30.0;

// Upper arc z = cz + sqrt(R² − (s − cs)²) with derivatives.
ProfilePoint upperArc(double cs, double cz, double radius, double s) {
  const double w = s - cs;
  const double q = std::sqrt(std::fmax(radius * radius - w * w, 1e-24));
  return {cz + q, -w / q, -radius * radius / (q * q * q)};
}

}  // namespace

Rail60E1::Rail60E1() {
  // R80 centre on the line from the R300 centre (0, −300) through the tangent point at s1.
  const double sinA = s1_ / kR300;
  const double cosA = std::sqrt(1.0 - sinA * sinA);
  c80s_ = (kR300 - kR80) * sinA;
  c80z_ = -kR300 + (kR300 - kR80) * cosA;
  // R13 centre on the line from the R80 centre through the tangent point at s2.
  const double sinB = (s2_ - c80s_) / kR80;
  const double cosB = std::sqrt(1.0 - sinB * sinB);
  c13s_ = c80s_ + (kR80 - kR13) * sinB;
  c13z_ = c80z_ + (kR80 - kR13) * cosB;
  // Tangent point of the 1:20 flank on R13: dz/ds = −20.
  const double norm = std::sqrt(1.0 + kFlankSlope * kFlankSlope);
  sFlank_ = c13s_ + kR13 * kFlankSlope / norm;
  zFlank_ = c13z_ + kR13 / norm;
  sEnd_mm_ = sFlank_ + (kFlankDepth_mm + zFlank_) / kFlankSlope;
}

ProfilePoint Rail60E1::evaluatePositive(double s) const {
  if (s <= s1_) return upperArc(0.0, -kR300, kR300, s);
  if (s <= s2_) return upperArc(c80s_, c80z_, kR80, s);
  if (s <= sFlank_) return upperArc(c13s_, c13z_, kR13, s);
  return {zFlank_ - kFlankSlope * (s - sFlank_), -kFlankSlope, 0.0};
}

ProfilePoint Rail60E1::evaluate(double s) const {
  assert(std::fabs(s) <= sEnd_mm_ + 1e-9);
  if (s >= 0.0) return evaluatePositive(s);
  const ProfilePoint p = evaluatePositive(-s);
  return {p.z_mm, -p.dz, p.d2z_mm};
}

}  // namespace railcosim::dynamics::profiles
