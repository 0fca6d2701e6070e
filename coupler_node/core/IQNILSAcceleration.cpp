#include "coupler_node/core/IQNILSAcceleration.hpp"

#include <cmath>
#include <vector>

#include <Eigen/Dense>

namespace railcosim::coupler::core {

IQNILSAcceleration::IQNILSAcceleration(double initialOmega, int maxColumns, int reuseSteps,
                                       double filterEpsilon)
    : initialOmega_(initialOmega),
      maxColumns_(maxColumns),
      reuseSteps_(reuseSteps),
      epsilon_(filterEpsilon) {}

void IQNILSAcceleration::beginStep(const Eigen::VectorXd& weights) {
  weights_ = weights;
  current_.clear();
  first_ = true;
  lastUsedColumns_ = 0;
}

Eigen::VectorXd IQNILSAcceleration::next(const Eigen::VectorXd& x, const Eigen::VectorXd& h) {
  const Eigen::VectorXd r = h - x;
  if (!first_) {
    current_.push_front(Column{r - previousResidual_, h - previousOutput_});
    if (static_cast<int>(current_.size()) > maxColumns_) current_.pop_back();
  }
  first_ = false;
  previousResidual_ = r;
  previousOutput_ = h;

  // Candidate columns, newest first: this step's, then past steps'.
  std::vector<const Column*> candidates;
  for (const auto& c : current_) candidates.push_back(&c);
  for (const auto& step : past_) {
    for (const auto& c : step) candidates.push_back(&c);
  }

  // QR2 filter by modified Gram-Schmidt in the weighted space, newest columns kept first.
  const Eigen::Index n = r.size();
  std::vector<Eigen::VectorXd> q;
  std::vector<const Column*> kept;
  Eigen::MatrixXd rMatrix = Eigen::MatrixXd::Zero(maxColumns_, maxColumns_);
  for (const Column* c : candidates) {
    if (static_cast<int>(kept.size()) >= maxColumns_) break;
    const Eigen::VectorXd v = c->dr.cwiseProduct(weights_);
    const double norm = v.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) continue;
    Eigen::VectorXd w = v;
    Eigen::VectorXd coeff = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(q.size()));
    for (int pass = 0; pass < 2; ++pass) {  // re-orthogonalise once for stability
      for (std::size_t j = 0; j < q.size(); ++j) {
        const double d = q[j].dot(w);
        coeff[static_cast<Eigen::Index>(j)] += d;
        w -= d * q[j];
      }
    }
    const double rest = w.norm();
    if (rest < epsilon_ * norm) continue;
    const auto col = static_cast<Eigen::Index>(kept.size());
    rMatrix.block(0, col, col, 1) = coeff;
    rMatrix(col, col) = rest;
    q.push_back(w / rest);
    kept.push_back(c);
  }
  lastUsedColumns_ = static_cast<int>(kept.size());
  if (kept.empty()) return x + initialOmega_ * r;

  const auto m = static_cast<Eigen::Index>(kept.size());
  Eigen::MatrixXd qMatrix(n, m);
  for (Eigen::Index j = 0; j < m; ++j) qMatrix.col(j) = q[static_cast<std::size_t>(j)];
  const Eigen::VectorXd rhs = -(qMatrix.transpose() * r.cwiseProduct(weights_));
  const Eigen::VectorXd alpha =
      rMatrix.topLeftCorner(m, m).triangularView<Eigen::Upper>().solve(rhs);
  Eigen::VectorXd out = h;
  for (Eigen::Index j = 0; j < m; ++j) out += alpha[j] * kept[static_cast<std::size_t>(j)]->dh;
  return out;
}

void IQNILSAcceleration::saveState(railcosim::core::StateWriter& out) const {
  out.putInteger("iqn_ils.past_steps", static_cast<std::int64_t>(past_.size()));
  for (const auto& step : past_) {
    out.putInteger("iqn_ils.columns", static_cast<std::int64_t>(step.size()));
    for (const Column& c : step) {
      out.put("iqn_ils.v", c.dr);
      out.put("iqn_ils.w", c.dh);
    }
  }
}

void IQNILSAcceleration::restoreState(railcosim::core::StateReader& in, long size) {
  const auto steps = in.integer("iqn_ils.past_steps");
  if (steps < 0 || steps > reuseSteps_) {
    in.fail("IQN-ILS history of " + std::to_string(steps) +
            " steps, coupling.iqn_ils.reuse_steps is " + std::to_string(reuseSteps_));
  }
  past_.clear();
  for (std::int64_t s = 0; s < steps; ++s) {
    const auto n = in.integer("iqn_ils.columns");
    if (n < 0 || n > maxColumns_) in.fail("IQN-ILS step with " + std::to_string(n) + " columns");
    std::deque<Column> step;
    for (std::int64_t j = 0; j < n; ++j) {
      Column c;
      c.dr = in.vector("iqn_ils.v", size);
      c.dh = in.vector("iqn_ils.w", size);
      step.push_back(std::move(c));
    }
    past_.push_back(std::move(step));
  }
}

void IQNILSAcceleration::endStep() {
  if (reuseSteps_ <= 0) return;
  if (!current_.empty()) past_.push_front(current_);
  while (static_cast<int>(past_.size()) > reuseSteps_) past_.pop_back();
}

}  // namespace railcosim::coupler::core
