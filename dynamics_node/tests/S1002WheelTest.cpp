// S1002 wheel profile (EN 13715) from the DLR / Netter et al. section polynomials
// (the project's reference-data notes, references.md, "Wheel profile S1002").
#include "dynamics_node/core/profiles/S1002Wheel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace railcosim::dynamics::profiles {

// Adjacent sections meet with continuous height and slope (references.md: within 1e-4 mm).
// Measured with the published coefficients: every joint is below 1e-7 mm except C/D at
// S = −35, where the published equations leave 1.18e-4 mm (constant 16.446 of section D is
// given to three decimals only); the slope there is continuous to 8e-6. We keep the published
// numbers and state this joint's tolerance separately instead of retuning a constant.
TEST(S1002WheelTest, SectionsMeetWithContinuousHeightAndSlope) {
  const std::pair<char, double> boundaries[] = {{'H', S1002Wheel::kSH}, {'G', S1002Wheel::kSG},
                                                {'F', S1002Wheel::kSF}, {'E', S1002Wheel::kSE},
                                                {'D', S1002Wheel::kSD}, {'C', S1002Wheel::kSC},
                                                {'B', S1002Wheel::kSB}};
  for (const auto& [left, s] : boundaries) {
    const char right = static_cast<char>(left - 1);  // sections run H, G, ..., A towards +S
    const auto a = S1002Wheel::evaluateSection(left, s);
    const auto b = S1002Wheel::evaluateSection(right, s);
    const double heightTol = (left == 'D') ? 1.5e-4 : 1e-4;
    EXPECT_NEAR(a.z_mm, b.z_mm, heightTol) << "height jump between " << left << " and " << right;
    EXPECT_NEAR(a.dz, b.dz, 1e-4) << "slope jump between " << left << " and " << right;
  }
}

// Flange height 28 mm at S = −55 (tip of the R12 arc), F(0) = 0 at the taping line.
TEST(S1002WheelTest, FlangeHeightAndTapingLine) {
  const S1002Wheel w;
  EXPECT_NEAR(w.evaluate(0.0).z_mm, 0.0, 1e-12);
  EXPECT_NEAR(w.evaluate(-55.0).z_mm, 28.0, 1e-9);
  double fmax = -1e9, smax = 0.0;
  for (double s = -70.0; s <= 60.0; s += 0.01) {
    const double f = w.evaluate(s).z_mm;
    if (f > fmax) fmax = f, smax = s;
  }
  EXPECT_NEAR(fmax, 28.0, 1e-6);
  EXPECT_NEAR(smax, -55.0, 0.02);
}

// The steepest part of the flange flank (section E) is the straight line with slope
// 2.7475 → 70.0° flange angle, the value quoted for S1002.
TEST(S1002WheelTest, FlangeAngleIsAbout70Degrees) {
  const S1002Wheel w;
  const double angle = std::atan(std::fabs(w.evaluate(-39.0).dz));
  EXPECT_NEAR(angle * 180.0 / M_PI, 70.0, 0.05);
}

// Tread slope at the taping line is the linear coefficient of section B (−3.3585e-2, about
// 1:30), and the field-side chamfer (section A) is 1:15.
TEST(S1002WheelTest, TreadSlopes) {
  const S1002Wheel w;
  EXPECT_NEAR(w.evaluate(0.0).dz, -3.358537058e-2, 1e-12);
  EXPECT_NEAR(w.evaluate(45.0).dz, -1.0 / 15.0, 1e-8);
}

// Derivatives are analytic: compare with central differences inside each section.
TEST(S1002WheelTest, DerivativesMatchFiniteDifferences) {
  const S1002Wheel w;
  const double h = 1e-3;  // section C cancels terms of 1e5 mm: keep round-off small
  for (double s : {-66.0, -56.0, -45.0, -39.0, -36.5, -30.0, -10.0, 0.0, 20.0, 45.0}) {
    const auto p = w.evaluate(s);
    const double fd1 = (w.evaluate(s + h).z_mm - w.evaluate(s - h).z_mm) / (2 * h);
    const double fd2 = (w.evaluate(s + h).z_mm - 2 * p.z_mm + w.evaluate(s - h).z_mm) / (h * h);
    EXPECT_NEAR(p.dz, fd1, 1e-6 * (1 + std::fabs(fd1))) << "s = " << s;
    EXPECT_NEAR(p.d2z_mm, fd2, 1e-3 * (1 + std::fabs(fd2))) << "s = " << s;
  }
}

}  // namespace railcosim::dynamics::profiles
