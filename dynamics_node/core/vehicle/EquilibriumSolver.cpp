#include "dynamics_node/core/vehicle/EquilibriumSolver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/LU>

#include "dynamics_node/core/vehicle/FdJacobian.hpp"

namespace railcosim::dynamics::vehicle {

Equilibrium EquilibriumSolver::solve(const MultibodySystem& sys, double t_s, int maxIterations,
                                     const double* loads) {
  const int n = sys.stateSize(), nq = sys.nq();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n), f(n);

  // Lower each wheelset onto the rails: bisection on its vertical acceleration.
  for (const ContactWheelset& w : sys.wheelsets()) {
    const int iz = sys.frames()[static_cast<std::size_t>(w.frame)].dof[2];
    double lo = -0.01, hi = 0.005;  // [m]: loaded (pushed up) ... floating (falls)
    for (int k = 0; k < 80; ++k) {
      y[iz] = 0.5 * (lo + hi);
      sys.rhs(t_s, y.data(), f.data(), loads);
      (f[nq + iz] > 0.0 ? lo : hi) = y[iz];
    }
    y[iz] = 0.5 * (lo + hi);
  }

  // Unknowns: all states but the cyclic angles; equations: all rates but theirs.
  std::vector<int> keep;
  for (int i = 0; i < n; ++i) {
    if (std::find(sys.cyclic().begin(), sys.cyclic().end(), i) == sys.cyclic().end()) {
      keep.push_back(i);
    }
  }
  const int m = static_cast<int>(keep.size());
  auto residual = [&](const Eigen::VectorXd& yy) {
    Eigen::VectorXd ff(n);
    sys.rhs(t_s, yy.data(), ff.data(), loads);
    Eigen::VectorXd r(m);
    for (int k = 0; k < m; ++k) r[k] = ff[keep[static_cast<std::size_t>(k)]];
    return r;
  };
  auto norm = [&](const Eigen::VectorXd& r) { return r.cwiseAbs().maxCoeff(); };

  Equilibrium out;
  Eigen::VectorXd r = residual(y);
  for (int it = 0; it < maxIterations; ++it) {
    out.iterations = it + 1;
    const Eigen::MatrixXd Jfull = FdJacobian::compute(sys, t_s, y, loads);
    Eigen::MatrixXd J(m, m);
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b) {
        J(a, b) = Jfull(keep[static_cast<std::size_t>(a)], keep[static_cast<std::size_t>(b)]);
      }
    }
    const Eigen::VectorXd dx = J.partialPivLu().solve(-r);
    double lambda = 1.0;
    Eigen::VectorXd yn = y;
    Eigen::VectorXd rn = r;
    for (int ls = 0; ls < 12; ++ls) {
      yn = y;
      for (int k = 0; k < m; ++k) yn[keep[static_cast<std::size_t>(k)]] += lambda * dx[k];
      rn = residual(yn);
      if (norm(rn) < norm(r) || norm(r) < 1e-9) break;
      lambda *= 0.5;
    }
    const double step = lambda * dx.cwiseAbs().maxCoeff();
    y = yn;
    r = rn;
    if (step < 1e-14 || norm(r) < 1e-10) break;
  }
  Eigen::VectorXd ff(n);
  sys.rhs(t_s, y.data(), ff.data(), loads);
  out.maxAcceleration = ff.segment(nq, nq).cwiseAbs().maxCoeff();
  if (!(out.maxAcceleration < 1e-6)) {
    throw std::runtime_error("vehicle: static equilibrium not found (max acceleration " +
                             std::to_string(out.maxAcceleration) + ")");
  }
  out.state = y;
  return out;
}

}  // namespace railcosim::dynamics::vehicle
