// Kalker's linear-theory coefficients, Kalker (1990) Table E.3.
#include "dynamics_node/core/contact/KalkerCoefficients.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace railcosim::dynamics::contact {

// Published entries are reproduced at the table nodes (a/b = 1, 0.5, 0.1 and b/a = 0.5, 0.1).
TEST(KalkerCoefficientsTest, ReproducesPublishedEntries) {
  auto c = KalkerCoefficients::at(1.0, 0.25);
  EXPECT_NEAR(c.c11, 4.12, 1e-12);
  EXPECT_NEAR(c.c22, 3.67, 1e-12);
  EXPECT_NEAR(c.c23, 1.47, 1e-12);
  EXPECT_NEAR(c.c33, 1.19, 1e-12);
  c = KalkerCoefficients::at(0.5, 0.0);
  EXPECT_NEAR(c.c11, 2.88, 1e-12);
  EXPECT_NEAR(c.c22, 2.88, 1e-12);
  EXPECT_NEAR(c.c23, 0.827, 1e-12);
  c = KalkerCoefficients::at(0.1, 0.5);
  EXPECT_NEAR(c.c11, 4.85, 1e-12);
  EXPECT_NEAR(c.c22, 2.53, 1e-12);
  EXPECT_NEAR(c.c23, 0.731, 1e-12);
  c = KalkerCoefficients::at(2.0, 0.5);  // b/a = 0.5
  EXPECT_NEAR(c.c11, 6.11, 1e-12);
  EXPECT_NEAR(c.c22, 5.56, 1e-12);
  EXPECT_NEAR(c.c23, 2.96, 1e-12);
  c = KalkerCoefficients::at(10.0, 0.25);  // b/a = 0.1
  EXPECT_NEAR(c.c11, 11.7, 1e-12);
  EXPECT_NEAR(c.c22, 12.8, 1e-12);
  EXPECT_NEAR(c.c23, 14.6, 1e-12);
}

// Between rows: linear in a/b; between ν columns: inside the bracket of the columns.
TEST(KalkerCoefficientsTest, InterpolatesBetweenNodes) {
  EXPECT_NEAR(KalkerCoefficients::at(0.55, 0.0).c11, 0.5 * (2.88 + 2.98), 1e-12);
  EXPECT_NEAR(KalkerCoefficients::at(1.0 / 0.85, 0.5).c22, 0.5 * (4.39 + 4.16), 1e-12);
  const auto c = KalkerCoefficients::at(1.0, 0.28);
  EXPECT_GT(c.c11, 4.12);
  EXPECT_LT(c.c11, 5.20);
  EXPECT_GT(c.c22, 3.67);
  EXPECT_LT(c.c22, 3.98);
  // Kalker's limit C22 → π²/4 = 2.47 for a/b → 0 is approached by the first row (2.51–2.53).
  EXPECT_NEAR(KalkerCoefficients::at(0.1, 0.28).c22, M_PI * M_PI / 4.0, 0.07);
  // Clamped outside the table.
  EXPECT_DOUBLE_EQ(KalkerCoefficients::at(20.0, 0.25).c11, 11.7);
  EXPECT_THROW(KalkerCoefficients::at(1.0, 0.7), std::invalid_argument);
}

}  // namespace railcosim::dynamics::contact
