#pragma once

#include <string>
#include <vector>

#include "dynamics_node/core/profiles/Profile.hpp"

namespace railcosim::dynamics::profiles {

/// A profile given as points (measured or worn wheels and rails), interpolated by a natural
/// cubic spline so that slope and curvature are continuous.
///
/// Point files: two numeric columns [mm] per line, separated by white space, ',' or ';'; lines
/// starting with '#' and blank lines are ignored. Column 1 is s (strictly increasing), column 2 is
/// z, with the conventions of Profile (wheel: S from the taping line and F(S); rail: lateral from
/// the top centre towards the field side and height). The spline passes through every point, so
/// measurement noise shows up in the curvature: smooth measured data before use.
class PointProfile final : public Profile {
 public:
  /// Throws std::invalid_argument naming the problem if the points are unusable.
  PointProfile(std::string name, std::vector<double> s_mm, std::vector<double> z_mm);

  /// Read a point file; errors name the file and line.
  static PointProfile fromFile(const std::string& path);

  ProfilePoint evaluate(double s_mm) const override;
  double sMin_mm() const override { return s_.front(); }
  double sMax_mm() const override { return s_.back(); }
  std::string name() const override { return name_; }

 private:
  std::string name_;
  std::vector<double> s_, z_, m_;  // m_ = second derivatives at the knots
};

}  // namespace railcosim::dynamics::profiles
