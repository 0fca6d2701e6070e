#pragma once

#include <cmath>

#include "fluid_node/core/EulerFlux.hpp"

namespace railcosim::fluid::test {

/// Exact solution of the Riemann problem of the 1D Euler equations for an ideal gas
/// (Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics, 3rd ed., ch. 4:
/// pressure function §4.3.1, Newton iteration §4.3.2, sampling §4.5). Test reference only.
class ExactRiemannSolver {
 public:
  ExactRiemannSolver(const core::Primitive& left, const core::Primitive& right, double gamma)
      : l_(left),
        r_(right),
        g_(gamma),
        cl_(std::sqrt(gamma * left.p / left.rho)),
        cr_(std::sqrt(gamma * right.p / right.rho)) {
    double p = std::max(1e-8, 0.5 * (l_.p + r_.p));
    for (int k = 0; k < 100; ++k) {
      double dl = 0.0;
      double dr = 0.0;
      const double f =
          pressureFunction(p, l_, cl_, &dl) + pressureFunction(p, r_, cr_, &dr) + (r_.u - l_.u);
      const double pNew = std::max(1e-10, p - f / (dl + dr));
      if (std::fabs(pNew - p) < 1e-14 * p) {
        p = pNew;
        break;
      }
      p = pNew;
    }
    pStar_ = p;
    double d = 0.0;
    uStar_ = 0.5 * (l_.u + r_.u) +
             0.5 * (pressureFunction(p, r_, cr_, &d) - pressureFunction(p, l_, cl_, &d));
  }

  double pStar() const { return pStar_; }
  double uStar() const { return uStar_; }

  /// State at x/t = xi.
  core::Primitive sample(double xi) const {
    const double g = g_;
    if (xi <= uStar_) {
      if (pStar_ > l_.p) {  // left shock
        const double s =
            l_.u - cl_ * std::sqrt((g + 1) / (2 * g) * pStar_ / l_.p + (g - 1) / (2 * g));
        if (xi <= s) return l_;
        const double ratio = pStar_ / l_.p;
        const double rho = l_.rho * (ratio + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * ratio + 1);
        return {rho, uStar_, pStar_};
      }
      const double head = l_.u - cl_;
      const double cStar = cl_ * std::pow(pStar_ / l_.p, (g - 1) / (2 * g));
      const double tail = uStar_ - cStar;
      if (xi <= head) return l_;
      if (xi >= tail) return {l_.rho * std::pow(pStar_ / l_.p, 1 / g), uStar_, pStar_};
      const double c = 2 / (g + 1) * (cl_ + (g - 1) / 2 * (l_.u - xi));
      const double u = 2 / (g + 1) * (cl_ + (g - 1) / 2 * l_.u + xi);
      const double rho = l_.rho * std::pow(c / cl_, 2 / (g - 1));
      return {rho, u, l_.p * std::pow(c / cl_, 2 * g / (g - 1))};
    }
    if (pStar_ > r_.p) {  // right shock
      const double s =
          r_.u + cr_ * std::sqrt((g + 1) / (2 * g) * pStar_ / r_.p + (g - 1) / (2 * g));
      if (xi >= s) return r_;
      const double ratio = pStar_ / r_.p;
      const double rho = r_.rho * (ratio + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * ratio + 1);
      return {rho, uStar_, pStar_};
    }
    const double head = r_.u + cr_;
    const double cStar = cr_ * std::pow(pStar_ / r_.p, (g - 1) / (2 * g));
    const double tail = uStar_ + cStar;
    if (xi >= head) return r_;
    if (xi <= tail) return {r_.rho * std::pow(pStar_ / r_.p, 1 / g), uStar_, pStar_};
    const double c = 2 / (g + 1) * (cr_ - (g - 1) / 2 * (r_.u - xi));
    const double u = 2 / (g + 1) * (-cr_ + (g - 1) / 2 * r_.u + xi);
    const double rho = r_.rho * std::pow(c / cr_, 2 / (g - 1));
    return {rho, u, r_.p * std::pow(c / cr_, 2 * g / (g - 1))};
  }

 private:
  double pressureFunction(double p, const core::Primitive& k, double ck, double* deriv) const {
    const double g = g_;
    if (p > k.p) {
      const double a = 2 / ((g + 1) * k.rho);
      const double b = (g - 1) / (g + 1) * k.p;
      const double s = std::sqrt(a / (p + b));
      *deriv = s * (1 - 0.5 * (p - k.p) / (p + b));
      return (p - k.p) * s;
    }
    const double ratio = p / k.p;
    *deriv = 1 / (k.rho * ck) * std::pow(ratio, -(g + 1) / (2 * g));
    return 2 * ck / (g - 1) * (std::pow(ratio, (g - 1) / (2 * g)) - 1);
  }

  core::Primitive l_, r_;
  double g_, cl_, cr_;
  double pStar_ = 0.0, uStar_ = 0.0;
};

}  // namespace railcosim::fluid::test
