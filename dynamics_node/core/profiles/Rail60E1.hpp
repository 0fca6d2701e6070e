#pragma once

#include "dynamics_node/core/profiles/Profile.hpp"

namespace railcosim::dynamics::profiles {

/// The 60E1 (UIC60, EN 13674-1) rail head: R300 crown, R80 and R13 arcs, then a 1:20 flank.
/// CHN60 (TB/T 2344) shares this head geometry (references.md, "Rail 60E1").
///
/// Coordinates: s lateral from the rail top centre (symmetric head, so the sign of s does not
/// matter), z height [mm], z = 0 at the crown, in the uninclined rail frame. The arc centres are
/// placed from the published transition points |s| = 10.228 mm (R300→R80) and 26.0265 mm
/// (R80→R13) so that adjacent arcs are exactly tangent; the result agrees with the published
/// centres (±7.5005, −80.128) and (±23.016, −14.949) to 1e-3 mm. The flank continues with slope
/// 1:20 (from the vertical) down to 30 mm below the crown, enough for flange contact.
class Rail60E1 final : public Profile {
 public:
  Rail60E1();

  ProfilePoint evaluate(double s_mm) const override;
  double sMin_mm() const override { return -sEnd_mm_; }
  double sMax_mm() const override { return sEnd_mm_; }
  std::string name() const override { return "60e1"; }

  /// Centres of the R80 and R13 arcs for s > 0 [mm] (for tests against the published values).
  double r80CentreS_mm() const { return c80s_; }
  double r80CentreZ_mm() const { return c80z_; }
  double r13CentreS_mm() const { return c13s_; }
  double r13CentreZ_mm() const { return c13z_; }
  /// Start of the 1:20 flank (tangent point on R13) [mm].
  double flankStartS_mm() const { return sFlank_; }
  double flankStartZ_mm() const { return zFlank_; }

 private:
  ProfilePoint evaluatePositive(double s) const;

  double s1_ = 10.228;   // R300 → R80
  double s2_ = 26.0265;  // R80 → R13
  double c80s_ = 0.0, c80z_ = 0.0, c13s_ = 0.0, c13z_ = 0.0;
  double sFlank_ = 0.0, zFlank_ = 0.0;
  double sEnd_mm_ = 0.0;
};

}  // namespace railcosim::dynamics::profiles
