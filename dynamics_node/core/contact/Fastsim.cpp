#include "dynamics_node/core/contact/Fastsim.hpp"

#include <cmath>
#include <stdexcept>

namespace railcosim::dynamics::contact {

Fastsim::Fastsim(int strips, int elements) : strips_(strips), elements_(elements) {
  if (strips < 2 || elements < 2 || strips > 1000 || elements > 1000) {
    throw std::invalid_argument("FASTSIM grid: strips and elements must be in [2, 1000]");
  }
}

CreepForce Fastsim::forces(const CreepInput& in, const KalkerCoefficientSet& c) const {
  const double a = in.a_m, b = in.b_m, G = in.shearModulus_Pa;
  if (!(a > 0.0 && b > 0.0 && in.normalLoad_N > 0.0)) return {};
  const double L1 = 8.0 * a / (3.0 * c.c11 * G);
  const double L2 = 8.0 * a / (3.0 * c.c22 * G);
  const double L3 = M_PI * a * std::sqrt(a / b) / (4.0 * c.c23 * G);
  const double dy = 2.0 * b / strips_;

  // Discrete integral of the parabolic pressure shape at the element centres (the points where
  // the bound is applied), for the normalisation to N. Per strip, with a_y = a(y) and n
  // elements, Σ x_i² dx = (2 a_y³/3)(1 − 1/n²), so the strip sum is (2 a_y³/a²)(2/3 + 1/(3n²)).
  const double n2 = static_cast<double>(elements_) * elements_;
  double shapeSum = 0.0;
  for (int j = 0; j < strips_; ++j) {
    const double y = -b + (j + 0.5) * dy;
    const double ay = a * std::sqrt(1.0 - (y / b) * (y / b));
    shapeSum += 2.0 * ay * ay * ay / (a * a) * (2.0 / 3.0 + 1.0 / (3.0 * n2)) * dy;
  }
  const double p0 = in.normalLoad_N / shapeSum;  // pressure = p0 · shape
  const double mu = in.friction;

  double fx = 0.0, fy = 0.0, mz = 0.0;
  for (int j = 0; j < strips_; ++j) {
    const double y = -b + (j + 0.5) * dy;
    const double ay = a * std::sqrt(1.0 - (y / b) * (y / b));
    const double dx = 2.0 * ay / elements_;
    const double sx = in.xi / L1 - in.phi_1pm * y / L3;  // x slip rate is constant on a strip
    // Traction at element centres; march from the leading edge x = a(y).
    double px = 0.0, py = 0.0, xPrev = ay, step = 0.5 * dx;
    for (int i = 0; i < elements_; ++i) {
      const double x = ay - (i + 0.5) * dx;
      px -= step * sx;
      py -= step * (in.eta / L2 + in.phi_1pm * 0.5 * (x + xPrev) / L3);
      const double bound = mu * p0 * std::fmax(0.0, 1.0 - (x / a) * (x / a) - (y / b) * (y / b));
      const double q2 = px * px + py * py;
      if (q2 > bound * bound) {  // sliding: traction at the bound, in the direction it points
        const double sc = bound / std::sqrt(q2);
        px *= sc;
        py *= sc;
      }
      const double dA = dx * dy;
      fx += px * dA;
      fy += py * dA;
      mz += (x * py - y * px) * dA;
      xPrev = x;
      step = dx;
    }
  }
  return {fx, fy, mz};
}

}  // namespace railcosim::dynamics::contact
