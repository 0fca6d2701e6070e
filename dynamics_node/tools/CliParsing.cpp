#include "dynamics_node/tools/CliParsing.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace railcosim::dynamics::tools {
namespace {

double number(const std::string& s, const std::string& option, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) {
    throw std::invalid_argument(option + ": '" + s + "' is not a number (" + what + ")");
  }
  return v;
}

}  // namespace

std::vector<double> parseRange(const std::string& text, const std::string& option) {
  const std::string form = "expected VALUE or START:STOP:STEP";
  const auto a = text.find(':');
  if (a == std::string::npos) return {number(text, option, form)};
  const auto b = text.find(':', a + 1);
  if (b == std::string::npos || text.find(':', b + 1) != std::string::npos) {
    throw std::invalid_argument(option + ": '" + text + "': " + form);
  }
  const double start = number(text.substr(0, a), option, form);
  const double stop = number(text.substr(a + 1, b - a - 1), option, form);
  const double step = number(text.substr(b + 1), option, form);
  if (!(step > 0.0)) throw std::invalid_argument(option + ": STEP must be > 0");
  if (stop < start) throw std::invalid_argument(option + ": STOP must be >= START");
  const double count = std::floor((stop - start) / step + 1e-9) + 1.0;
  if (count > 100000.0) throw std::invalid_argument(option + ": more than 100000 values");
  std::vector<double> out;
  for (int i = 0; i < static_cast<int>(count); ++i) out.push_back(start + i * step);
  return out;
}

double parseInclination(const std::string& text, const std::string& option) {
  if (text == "0" || text == "none") return 0.0;
  const auto sep = text.find_first_of("/:");
  if (sep == std::string::npos || text.substr(0, sep) != "1") {
    throw std::invalid_argument(
        option + ": '" + text +
        "' (allowed: 1/N or 1:N with N in [5, 1000], e.g. 1/40, 1/20; or 0)");
  }
  const double n = number(text.substr(sep + 1), option, "the N of 1/N");
  if (!(n >= 5.0 && n <= 1000.0)) {
    throw std::invalid_argument(option + ": N of 1/N must be in [5, 1000], got " + text);
  }
  return std::atan(1.0 / n);
}

}  // namespace railcosim::dynamics::tools
