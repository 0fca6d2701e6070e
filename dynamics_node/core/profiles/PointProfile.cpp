#include "dynamics_node/core/profiles/PointProfile.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace railcosim::dynamics::profiles {

PointProfile::PointProfile(std::string name, std::vector<double> s_mm, std::vector<double> z_mm)
    : name_(std::move(name)), s_(std::move(s_mm)), z_(std::move(z_mm)) {
  if (s_.size() != z_.size()) {
    throw std::invalid_argument("profile '" + name_ + "': s and z have different lengths");
  }
  if (s_.size() < 4) {
    throw std::invalid_argument("profile '" + name_ + "': needs at least 4 points, got " +
                                std::to_string(s_.size()));
  }
  for (std::size_t i = 0; i < s_.size(); ++i) {
    if (!std::isfinite(s_[i]) || !std::isfinite(z_[i])) {
      throw std::invalid_argument("profile '" + name_ + "': point " + std::to_string(i + 1) +
                                  " is not a finite number");
    }
    if (i > 0 && !(s_[i] > s_[i - 1])) {
      throw std::invalid_argument("profile '" + name_ + "': s must be strictly increasing (point " +
                                  std::to_string(i + 1) + ")");
    }
  }
  // Natural cubic spline: tridiagonal system for the knot second derivatives (Thomas algorithm).
  const std::size_t n = s_.size();
  m_.assign(n, 0.0);
  std::vector<double> c(n, 0.0), d(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = s_[i] - s_[i - 1];
    const double h1 = s_[i + 1] - s_[i];
    const double a = h0 / 6.0, b = (h0 + h1) / 3.0, cc = h1 / 6.0;
    const double r = (z_[i + 1] - z_[i]) / h1 - (z_[i] - z_[i - 1]) / h0;
    const double denom = b - a * c[i - 1];
    c[i] = cc / denom;
    d[i] = (r - a * d[i - 1]) / denom;
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m_[i] = d[i] - c[i] * m_[i + 1];
  }
}

PointProfile PointProfile::fromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("profile file '" + path + "': cannot be opened");
  std::vector<double> s, z;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::replace(line.begin(), line.end(), ';', ' ');
    std::replace(line.begin(), line.end(), '\t', ' ');
    const auto first = line.find_first_not_of(" \r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ls(line);
    double a = 0.0, b = 0.0;
    std::string extra;
    if (!(ls >> a >> b) || (ls >> extra)) {
      throw std::invalid_argument("profile file '" + path + "' line " + std::to_string(lineNo) +
                                  ": expected two numbers (s_mm z_mm)");
    }
    s.push_back(a);
    z.push_back(b);
  }
  return PointProfile(path, std::move(s), std::move(z));
}

ProfilePoint PointProfile::evaluate(double s) const {
  const double sc = std::clamp(s, s_.front(), s_.back());
  auto it = std::upper_bound(s_.begin(), s_.end(), sc);
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s_.begin() - 1, 0));
  if (i + 1 >= s_.size()) i = s_.size() - 2;
  const double h = s_[i + 1] - s_[i];
  const double a = (s_[i + 1] - sc) / h;
  const double b = (sc - s_[i]) / h;
  const double z = a * z_[i] + b * z_[i + 1] +
                   ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6.0;
  const double dz = (z_[i + 1] - z_[i]) / h +
                    (-(3.0 * a * a - 1.0) * m_[i] + (3.0 * b * b - 1.0) * m_[i + 1]) * h / 6.0;
  const double d2z = a * m_[i] + b * m_[i + 1];
  return {z, dz, d2z};
}

}  // namespace railcosim::dynamics::profiles
