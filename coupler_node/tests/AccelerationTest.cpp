// Fixed-point accelerations on linear problems H(x) = A x + b whose plain iteration diverges.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "coupler_node/core/AitkenAcceleration.hpp"
#include "coupler_node/core/ConstantRelaxation.hpp"
#include "coupler_node/core/IQNILSAcceleration.hpp"

namespace railcosim::coupler::core {
namespace {

struct LinearProblem {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  Eigen::VectorXd h(const Eigen::VectorXd& x) const { return a * x + b; }
  Eigen::VectorXd solution() const {
    const Eigen::MatrixXd i = Eigen::MatrixXd::Identity(a.rows(), a.cols());
    return (i - a).fullPivLu().solve(b);
  }
};

LinearProblem makeProblem(int n, double spectralScale) {
  LinearProblem p;
  p.a = Eigen::MatrixXd::Zero(n, n);
  p.b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  // Symmetric with eigenvalues -spectralScale * (1 .. 2): plain iteration diverges for > 1.
  Eigen::MatrixXd q = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i + 1 < n; ++i) q(i, i + 1) = q(i + 1, i) = 0.3;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(q);
  const Eigen::MatrixXd u = qr.householderQ();
  const Eigen::VectorXd lambda = -spectralScale * Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  p.a = u * lambda.asDiagonal() * u.transpose();
  return p;
}

template <class Acc>
int iterate(Acc& acc, const LinearProblem& p, double tol, int maxIt) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.b.size());
  acc.beginStep(Eigen::VectorXd::Ones(p.b.size()));
  for (int k = 0; k < maxIt; ++k) {
    const Eigen::VectorXd h = p.h(x);
    if ((h - x).norm() <= tol * h.norm()) return k;
    x = acc.next(x, h);
  }
  return maxIt;
}

TEST(Acceleration, ConstantRelaxationOneDivergesForSpectralRadiusAboveOne) {
  const auto p = makeProblem(6, 2.0);
  ConstantRelaxation acc(1.0);
  EXPECT_EQ(iterate(acc, p, 1e-10, 40), 40);
}

TEST(Acceleration, ConstantRelaxationConvergesWithOmegaBelowTheStabilityLimit) {
  // Iteration matrix (1 - w) I + w A has eigenvalues 1 - w (1 + s), s in [2, 4]: w = 0.3 gives
  // |1 - w (1 + s)| <= 0.5.
  const auto p = makeProblem(6, 2.0);
  ConstantRelaxation acc(0.3);
  EXPECT_LT(iterate(acc, p, 1e-10, 200), 200);
}

TEST(Acceleration, AitkenSolvesAScalarLinearProblemInTwoUpdates) {
  // For a scalar affine map Aitken's factor is the exact secant step (Irons & Tuck 1969).
  LinearProblem p;
  p.a = Eigen::MatrixXd::Constant(1, 1, -3.0);
  p.b = Eigen::VectorXd::Constant(1, 2.0);
  AitkenAcceleration acc(0.2);
  EXPECT_LE(iterate(acc, p, 1e-12, 10), 2);
}

TEST(Acceleration, IqnIlsSolvesAnNDimensionalLinearProblemInNPlusOneUpdates) {
  // On an affine map IQN-ILS is equivalent to GMRES (Haelterman et al. 2009, Comput. Struct. 87):
  // the residual vanishes after at most n + 1 iterations.
  const int n = 6;
  const auto p = makeProblem(n, 2.0);
  IQNILSAcceleration acc(0.2, 50, 0, 1e-12);
  EXPECT_LE(iterate(acc, p, 1e-9, 40), n + 2);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  acc.beginStep(Eigen::VectorXd::Ones(n));
  for (int k = 0; k < n + 2; ++k) x = acc.next(x, p.h(x));
  EXPECT_LE((x - p.solution()).norm(), 1e-8 * p.solution().norm());
}

TEST(Acceleration, IqnIlsReusesColumnsOfPastStepsToConvergeFaster) {
  const int n = 6;
  const auto p = makeProblem(n, 2.0);
  IQNILSAcceleration reuse(0.2, 50, 4, 1e-12);
  IQNILSAcceleration fresh(0.2, 50, 0, 1e-12);
  const int first = iterate(reuse, p, 1e-9, 40);
  reuse.endStep();
  const int second = iterate(reuse, p, 1e-9, 40);  // same Jacobian, different start not needed
  fresh.endStep();
  const int noReuse = iterate(fresh, p, 1e-9, 40);
  EXPECT_EQ(first, noReuse);
  EXPECT_LT(second, first);
}

TEST(Acceleration, IqnIlsFilterDropsDependentColumns) {
  // A map that only acts in one direction gives parallel residual differences; the QR filter
  // must keep one column and the iteration must still converge.
  LinearProblem p;
  const int n = 4;
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n).normalized();
  p.a = -2.5 * d * d.transpose();
  p.b = 3.0 * d;
  IQNILSAcceleration acc(0.1, 50, 0, 1e-8);
  EXPECT_LE(iterate(acc, p, 1e-10, 20), 4);
  EXPECT_LE(acc.columns(), 1);
}

}  // namespace
}  // namespace railcosim::coupler::core
