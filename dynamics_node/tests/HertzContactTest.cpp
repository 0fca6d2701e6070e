// Hertz elliptical contact (Johnson 1985, Contact Mechanics §4.2; Timoshenko & Goodier 1951,
// Theory of Elasticity §140, table of m and n).
#include "dynamics_node/core/contact/HertzContact.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace railcosim::dynamics::contact {

// Sphere of radius R on a plane: a = (3NR/(4E*))^(1/3), δ = a²/R, p0 = 3N/(2πa²).
TEST(HertzContactTest, SphereOnPlane) {
  const ElasticMaterial steel;
  const double R = 0.1, N = 1e4, Es = steel.contactModulus_Pa();
  const auto h = HertzContact::solve(1.0 / (2 * R), 1.0 / (2 * R), N, Es);
  const double a = std::cbrt(3 * N * R / (4 * Es));
  EXPECT_NEAR(h.a_m / a, 1.0, 1e-4);
  EXPECT_NEAR(h.b_m / a, 1.0, 1e-4);
  EXPECT_NEAR(h.delta_m / (a * a / R), 1.0, 1e-4);
  EXPECT_NEAR(h.p0_Pa / (3 * N / (2 * M_PI * a * a)), 1.0, 1e-4);
}

// Two crossed cylinders of equal radius R (equal curvature sums) give a circle of the sphere
// radius R (Johnson §4.2).
TEST(HertzContactTest, EqualCurvatureSumsGiveACircle) {
  const double R = 0.46, N = 8e4, Es = ElasticMaterial{}.contactModulus_Pa();
  const auto h = HertzContact::solve(0.5 / R, 0.5 / R, N, Es);
  EXPECT_NEAR(h.a_m / h.b_m, 1.0, 1e-9);
  EXPECT_NEAR(h.a_m / std::cbrt(3 * N * R / (4 * Es)), 1.0, 1e-4);
}

// Classical Hertz coefficients: a = m (3N/(4E*(A+B)))^(1/3), b = n (…)^(1/3) with
// cos θ = (B − A)/(A + B) (Timoshenko & Goodier, table in §140; given to 3–4 digits, so the
// agreement asked for is 0.3 %).
TEST(HertzContactTest, ReproducesTimoshenkoGoodierCoefficients) {
  struct Row {
    double thetaDeg, m, n;
  };
  const Row rows[] = {{30, 2.731, 0.493}, {40, 2.136, 0.567}, {50, 1.754, 0.641},
                      {60, 1.486, 0.717}, {70, 1.284, 0.802}, {80, 1.128, 0.893}};
  const double Es = ElasticMaterial{}.contactModulus_Pa(), N = 1e5;
  for (const auto& r : rows) {
    const double ct = std::cos(r.thetaDeg * M_PI / 180.0);
    const double sum = 10.0, B = 0.5 * sum * (1 + ct), A = 0.5 * sum * (1 - ct);
    const auto h = HertzContact::solve(A, B, N, Es);
    const double scale = std::cbrt(3 * N / (4 * Es * (A + B)));
    // A < B: the major axis lies along x (a).
    EXPECT_NEAR(h.a_m / scale, r.m, 3e-3 * r.m) << "theta " << r.thetaDeg;
    EXPECT_NEAR(h.b_m / scale, r.n, 3e-3 * r.n) << "theta " << r.thetaDeg;
  }
}

// Nonlinear normal stiffness: a ∝ N^(1/3), δ ∝ N^(2/3), N = K δ^(3/2); swapping the
// curvature sums swaps the axes.
TEST(HertzContactTest, LoadScalingAndStiffness) {
  const double Es = ElasticMaterial{}.contactModulus_Pa();
  const auto h1 = HertzContact::solve(1.1, 0.2, 1e4, Es);
  const auto h8 = HertzContact::solve(1.1, 0.2, 8e4, Es);
  EXPECT_NEAR(h8.a_m / h1.a_m, 2.0, 1e-12);
  EXPECT_NEAR(h8.delta_m / h1.delta_m, 4.0, 1e-12);
  const auto c = HertzContact::constants(1.1, 0.2, Es);
  EXPECT_NEAR(c.stiffness * std::pow(h8.delta_m, 1.5) / 8e4, 1.0, 1e-12);
  EXPECT_GT(h1.b_m, h1.a_m);  // smaller lateral curvature sum → longer lateral axis
  const auto sw = HertzContact::solve(0.2, 1.1, 1e4, Es);
  EXPECT_NEAR(sw.a_m, h1.b_m, 1e-15);
  EXPECT_NEAR(sw.b_m, h1.a_m, 1e-15);
}

TEST(HertzContactTest, RatioInversionRoundTrip) {
  for (double k : {0.999, 0.9, 0.5, 0.2, 0.05, 0.01}) {
    const double ratio = HertzContact::curvatureRatioFromAxisRatio(k);
    EXPECT_NEAR(HertzContact::axisRatioFromCurvatureRatio(ratio) / k, 1.0, 1e-9) << k;
  }
  EXPECT_THROW(HertzContact::constants(-1.0, 1.0, 1e11), std::invalid_argument);
}

}  // namespace railcosim::dynamics::contact
