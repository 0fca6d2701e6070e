#include "fluid_node/core/WakeBuffeting.hpp"

#include <algorithm>
#include <cmath>

namespace railcosim::fluid::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a well-mixed 64-bit hash.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double unitOpen(std::uint64_t bits) {  // (0, 1)
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

}  // namespace

double WakeBuffeting::gaussian(std::uint64_t step, std::uint64_t component) const {
  const std::uint64_t key = mix(mix(spec_.seed) ^ mix(step * 4 + component));
  const double u1 = unitOpen(mix(key));
  const double u2 = unitOpen(mix(key + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);  // Box–Muller
}

WakeBuffeting::State WakeBuffeting::advance(const State& s, std::uint64_t step, double dt,
                                            double speed) const {
  if (!spec_.enabled) return s;
  const double fc = spec_.strouhal * std::fabs(speed) / spec_.height_m;
  const double a = std::exp(-2.0 * kPi * fc * dt);
  const double b = std::sqrt(std::max(0.0, 1.0 - a * a));
  return {a * s.lift + b * gaussian(step, 0), a * s.side + b * gaussian(step, 1)};
}

}  // namespace railcosim::fluid::core
