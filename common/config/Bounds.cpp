#include "common/config/Bounds.hpp"

#include <cmath>
#include <sstream>

namespace railcosim::config {

bool Bounds::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool lowOk = minInclusive ? v >= min : v > min;
  const bool highOk = maxInclusive ? v <= max : v < max;
  return lowOk && highOk;
}

std::string Bounds::describe() const {
  const bool noMin = std::isinf(min);
  const bool noMax = std::isinf(max);
  std::ostringstream os;
  if (noMin && noMax) return "a finite number";
  if (noMax) {
    os << "a number " << (minInclusive ? ">= " : "> ") << min;
  } else if (noMin) {
    os << "a number " << (maxInclusive ? "<= " : "< ") << max;
  } else {
    os << "a number in " << (minInclusive ? '[' : '(') << min << ", " << max
       << (maxInclusive ? ']' : ')');
  }
  return os.str();
}

}  // namespace railcosim::config
