#include "dynamics_node/core/vehicle/FdJacobian.hpp"

namespace railcosim::dynamics::vehicle {

Eigen::MatrixXd FdJacobian::compute(const MultibodySystem& sys, double t_s,
                                    const Eigen::VectorXd& y, const double* loads, double step) {
  const Eigen::Index n = y.size();
  Eigen::MatrixXd J(n, n);
  Eigen::VectorXd yp = y, fp(n), fm(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    yp[j] = y[j] + step;
    sys.rhs(t_s, yp.data(), fp.data(), loads);
    yp[j] = y[j] - step;
    sys.rhs(t_s, yp.data(), fm.data(), loads);
    yp[j] = y[j];
    J.col(j) = (fp - fm) / (2.0 * step);
  }
  return J;
}

}  // namespace railcosim::dynamics::vehicle
