#include "coupler_node/core/ConvergenceMeasure.hpp"

#include <cmath>

namespace railcosim::coupler::core {

ResidualNorms ConvergenceMeasure::measure(const Eigen::VectorXd& r, const Eigen::VectorXd& h,
                                          const Eigen::VectorXd& w) const {
  ResidualNorms n;
  if (r.size() == 0) {
    n.converged = true;
    return n;
  }
  const double wr = r.cwiseProduct(w).norm();
  const double wh = h.cwiseProduct(w).norm();
  n.relative = wh > 0.0 ? wr / wh : (wr > 0.0 ? INFINITY : 0.0);
  n.absolute = r.norm() / std::sqrt(static_cast<double>(r.size()));
  n.converged = n.relative <= tolerance_.relative ||
                (tolerance_.absolute > 0.0 && n.absolute <= tolerance_.absolute);
  return n;
}

}  // namespace railcosim::coupler::core
