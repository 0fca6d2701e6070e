#pragma once

#include "dynamics_node/core/profiles/Profile.hpp"

namespace railcosim::dynamics::profiles {

/// The S1002 wheel profile (EN 13715) from its eight published section equations A–H
/// (DLR / Netter et al. polynomials; see the project's reference-data notes, references.md,
/// and docs/contact.md).
///
/// Coordinate s = S from the taping line, −70 mm (flange back) … +60 mm (field side); the value
/// is F(S) [mm], positive towards the flange tip (F(0) = 0, F(−55) = 28 mm flange height).
/// Derivatives are evaluated analytically on each section.
class S1002Wheel final : public Profile {
 public:
  /// Section boundaries [mm], from the flange back to the field side.
  static constexpr double kSH = -62.764705882;
  static constexpr double kSG = -49.662510381;
  static constexpr double kSF = -39.764473993;
  static constexpr double kSE = -38.426669071;
  static constexpr double kSD = -35.0;
  static constexpr double kSC = -26.0;
  static constexpr double kSB = 32.15796;

  ProfilePoint evaluate(double s_mm) const override;
  double sMin_mm() const override { return -70.0; }
  double sMax_mm() const override { return 60.0; }
  std::string name() const override { return "s1002"; }

  /// Evaluate one named section ('A'…'H') at s, also outside its range (for continuity checks).
  static ProfilePoint evaluateSection(char section, double s_mm);
};

}  // namespace railcosim::dynamics::profiles
