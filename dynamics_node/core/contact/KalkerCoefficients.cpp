#include "dynamics_node/core/contact/KalkerCoefficients.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railcosim::dynamics::contact {
namespace {

// Kalker (1990) Table E.3. Index [case][row][coefficient][nu]; case 0: g = a/b ≤ 1 (rows
// g = 0.1 … 1.0), case 1: g = b/a ≤ 1 (rows g = 0.1 … 1.0); coefficients C11, C22, C23, C33;
// ν = 0, 0.25, 0.5. C11–C23 cross-checked against the table as transcribed in the CONTACT
// program (Vollebregt & Kalker, m_hertz linrol); C33 is transcribed from Kalker (1990).
constexpr double kTable[2][10][4][3] = {
    {
        {{2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {0.334, 0.473, 0.731}, {6.42, 8.28, 11.7}},
        {{2.59, 3.37, 4.81}, {2.59, 2.63, 2.66}, {0.483, 0.603, 0.809}, {3.46, 4.27, 5.66}},
        {{2.68, 3.44, 4.80}, {2.68, 2.75, 2.81}, {0.607, 0.715, 0.889}, {2.49, 2.96, 3.72}},
        {{2.78, 3.53, 4.82}, {2.78, 2.88, 2.98}, {0.720, 0.823, 0.977}, {2.02, 2.32, 2.77}},
        {{2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {0.827, 0.929, 1.07}, {1.74, 1.93, 2.22}},
        {{2.98, 3.72, 4.91}, {2.98, 3.14, 3.31}, {0.930, 1.03, 1.18}, {1.56, 1.68, 1.86}},
        {{3.09, 3.81, 4.97}, {3.09, 3.28, 3.48}, {1.03, 1.14, 1.29}, {1.43, 1.50, 1.60}},
        {{3.19, 3.91, 5.05}, {3.19, 3.41, 3.65}, {1.13, 1.25, 1.40}, {1.34, 1.37, 1.42}},
        {{3.29, 4.01, 5.12}, {3.29, 3.54, 3.82}, {1.23, 1.36, 1.51}, {1.27, 1.27, 1.27}},
        {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}},
    },
    {
        {{10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}, {0.795, 0.526, 0.228}},
        {{6.96, 7.78, 8.82}, {6.96, 8.14, 9.79}, {5.72, 6.63, 7.89}, {0.828, 0.601, 0.341}},
        {{5.57, 6.34, 7.34}, {5.57, 6.40, 7.51}, {3.79, 4.32, 5.01}, {0.868, 0.674, 0.446}},
        {{4.84, 5.57, 6.57}, {4.84, 5.48, 6.31}, {2.88, 3.24, 3.70}, {0.912, 0.747, 0.549}},
        {{4.37, 5.10, 6.11}, {4.37, 4.90, 5.56}, {2.35, 2.62, 2.96}, {0.958, 0.819, 0.650}},
        {{4.06, 4.78, 5.80}, {4.06, 4.50, 5.04}, {2.01, 2.23, 2.50}, {1.01, 0.892, 0.751}},
        {{3.82, 4.54, 5.58}, {3.82, 4.21, 4.67}, {1.76, 1.95, 2.18}, {1.05, 0.965, 0.852}},
        {{3.65, 4.36, 5.42}, {3.65, 3.99, 4.39}, {1.58, 1.75, 1.94}, {1.10, 1.04, 0.954}},
        {{3.51, 4.22, 5.30}, {3.51, 3.81, 4.16}, {1.44, 1.59, 1.77}, {1.16, 1.11, 1.06}},
        {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}},
    }};

// Row coordinate x ∈ [0, 18]: 0..9 = a/b 0.1..1.0, 9..18 = b/a 1.0..0.1 (x = 18 − (10 g − 1)).
const double* column(int x, int coef) {
  if (x <= 9) return kTable[0][x][coef];
  return kTable[1][18 - x][coef];
}

// Parabola through (0, 1/c0), (0.25, 1/c1), (0.5, 1/c2), returned as a coefficient.
double acrossNu(const double c[3], double nu) {
  const double l0 = (nu - 0.25) * (nu - 0.5) / ((0.0 - 0.25) * (0.0 - 0.5));
  const double l1 = (nu - 0.0) * (nu - 0.5) / ((0.25 - 0.0) * (0.25 - 0.5));
  const double l2 = (nu - 0.0) * (nu - 0.25) / ((0.5 - 0.0) * (0.5 - 0.25));
  return 1.0 / (l0 / c[0] + l1 / c[1] + l2 / c[2]);
}

}  // namespace

KalkerCoefficientSet KalkerCoefficients::tableEntry(bool aLessThanB, int row, int nuIndex) {
  if (row < 0 || row > 9 || nuIndex < 0 || nuIndex > 2) {
    throw std::out_of_range("Kalker table: row 0..9, nu index 0..2");
  }
  const auto& r = kTable[aLessThanB ? 0 : 1][row];
  return {r[0][nuIndex], r[1][nuIndex], r[2][nuIndex], r[3][nuIndex]};
}

KalkerCoefficientSet KalkerCoefficients::at(double aOverB, double nu) {
  if (!(aOverB > 0.0) || !std::isfinite(aOverB)) {
    throw std::invalid_argument("Kalker coefficients: a/b must be positive");
  }
  if (!(nu >= 0.0 && nu <= 0.5)) {
    throw std::invalid_argument("Kalker coefficients: Poisson ratio must be in [0, 0.5]");
  }
  const double g = std::clamp(aOverB, 0.1, 10.0);
  const double x = (g <= 1.0) ? 10.0 * g - 1.0 : 18.0 - (10.0 / g - 1.0);
  const int i0 = std::min(static_cast<int>(std::floor(x)), 17);
  const double t = x - i0;
  double out[4];
  for (int coef = 0; coef < 4; ++coef) {
    double c[3];
    const double* lo = column(i0, coef);
    const double* hi = column(i0 + 1, coef);
    for (int k = 0; k < 3; ++k) c[k] = (1.0 - t) * lo[k] + t * hi[k];
    out[coef] = acrossNu(c, nu);
  }
  return {out[0], out[1], out[2], out[3]};
}

}  // namespace railcosim::dynamics::contact
