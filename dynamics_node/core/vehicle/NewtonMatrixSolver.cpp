#include "dynamics_node/core/vehicle/NewtonMatrixSolver.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/OrderingMethods>

namespace railcosim::dynamics::vehicle {
namespace {

constexpr std::size_t kMaxCachedFactorizations = 4;
/// Largest deviation of a q row of J from [0 I 0] accepted as that structure (a central
/// difference of q̇ = v gives ~1e-12).
constexpr double kIdentityRowTolerance = 1e-8;

}  // namespace

struct NewtonMatrixSolver::Factorization {
  double gamma = 0.0;
  // Reduced form.
  std::vector<double> D;         // (1 − γ G_k)⁻¹
  std::vector<int> gather;       // y[k] = r[gather[k]] (ordering and row pivoting)
  std::vector<int> order;        // x[order[i]] = z[i]
  Csr L, U;                      // strictly lower / strictly upper parts of the factors
  std::vector<double> invDiagU;  // 1 / U_ii
  // General form.
  using SparseLu = Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>>;
  std::unique_ptr<SparseLu> lu;
};

void NewtonMatrixSolver::Csr::fromDense(const Eigen::MatrixXd& m) {
  start.assign(1, 0);
  index.clear();
  value.clear();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (m(i, j) != 0.0) {
        index.push_back(static_cast<int>(j));
        value.push_back(m(i, j));
      }
    }
    start.push_back(static_cast<int>(index.size()));
  }
}

void NewtonMatrixSolver::Csr::multiplyAdd(double a, const double* x, double* y) const {
  const std::size_t rows = start.size() - 1;
  for (std::size_t i = 0; i < rows; ++i) {
    double s = 0.0;
    for (int p = start[i]; p < start[i + 1]; ++p) {
      s += value[static_cast<std::size_t>(p)] * x[index[static_cast<std::size_t>(p)]];
    }
    y[i] += a * s;
  }
}

NewtonMatrixSolver::NewtonMatrixSolver(int size, int nq, int ns) : n_(size), nq_(nq), ns_(ns) {
  if (size < 1) throw std::invalid_argument("Newton solver: size must be >= 1");
  if (nq < 0 || ns < 0 || (nq > 0 && 2 * nq + ns != size)) {
    throw std::invalid_argument("Newton solver: size must be 2 nq + ns");
  }
}

NewtonMatrixSolver::~NewtonMatrixSolver() = default;

void NewtonMatrixSolver::setJacobian(const Eigen::MatrixXd& J) {
  if (J.rows() != n_ || J.cols() != n_) throw std::invalid_argument("integrator: Jacobian size");
  jacobian_ = J;
  cache_.clear();
  current_ = nullptr;
  reduced_ = nq_ > 0;
  const int nq = nq_, ns = ns_;
  for (int i = 0; i < nq && reduced_; ++i) {
    for (int j = 0; j < n_; ++j) {
      if (std::fabs(J(i, j) - (j == nq + i ? 1.0 : 0.0)) > kIdentityRowTolerance) {
        reduced_ = false;
        break;
      }
    }
  }
  for (int k = 0; k < ns && reduced_; ++k) {
    for (int j = nq; j < n_; ++j) {
      if (j != 2 * nq + k && J(2 * nq + k, j) != 0.0) {
        reduced_ = false;
        break;
      }
    }
  }
  if (reduced_) {
    K_.fromDense(J.block(nq, 0, nq, nq));
    E_.fromDense(J.block(nq, 2 * nq, nq, ns));
    F_.fromDense(J.block(2 * nq, 0, ns, nq));
    G_.resize(static_cast<std::size_t>(ns));
    for (int k = 0; k < ns; ++k) G_[static_cast<std::size_t>(k)] = J(2 * nq + k, 2 * nq + k);
    w_.assign(static_cast<std::size_t>(ns), 0.0);
    r_.assign(static_cast<std::size_t>(nq), 0.0);
    z_.assign(static_cast<std::size_t>(nq), 0.0);
    sparse_ = Eigen::SparseMatrix<double>();
  } else {
    sparse_ = J.sparseView(0.0, 0.0);  // keeps every non-zero entry
  }
}

std::unique_ptr<NewtonMatrixSolver::Factorization> NewtonMatrixSolver::factorize(
    double gamma) const {
  auto f = std::make_unique<Factorization>();
  f->gamma = gamma;
  if (!reduced_) {
    Eigen::SparseMatrix<double> I(n_, n_);
    I.setIdentity();
    const Eigen::SparseMatrix<double> A = I - gamma * sparse_;
    f->lu = std::make_unique<Factorization::SparseLu>();
    f->lu->compute(A);
    if (f->lu->info() != Eigen::Success) return nullptr;
    return f;
  }
  const int nq = nq_, ns = ns_;
  const Eigen::MatrixXd& J = jacobian_;
  f->D.resize(static_cast<std::size_t>(ns));
  Eigen::VectorXd D(ns);
  for (int k = 0; k < ns; ++k) {
    const double d = 1.0 - gamma * G_[static_cast<std::size_t>(k)];
    if (d == 0.0) return nullptr;
    D[k] = 1.0 / d;
    f->D[static_cast<std::size_t>(k)] = D[k];
  }
  // E D F from the sparse blocks (the dense triple product would cost nq²·ns).
  const Eigen::SparseMatrix<double> Es = J.block(nq, 2 * nq, nq, ns).sparseView(0.0, 0.0);
  const Eigen::SparseMatrix<double> Fs = J.block(2 * nq, 0, ns, nq).sparseView(0.0, 0.0);
  const Eigen::SparseMatrix<double> EDF = Es * D.asDiagonal() * Fs;
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(nq, nq) - gamma * J.block(nq, nq, nq, nq) -
                      gamma * gamma * J.block(nq, 0, nq, nq);
  S -= gamma * gamma * gamma * Eigen::MatrixXd(EDF);
  // Fill-reducing symmetric ordering of S (AMD on the pattern of S + Sᵀ).
  Eigen::SparseMatrix<double> pattern = S.sparseView(0.0, 0.0);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
  Eigen::AMDOrdering<int>()(pattern, perm);
  f->order.assign(perm.indices().data(), perm.indices().data() + nq);
  Eigen::MatrixXd B(nq, nq);
  for (int i = 0; i < nq; ++i) {
    for (int j = 0; j < nq; ++j) {
      B(i, j) = S(f->order[static_cast<std::size_t>(i)], f->order[static_cast<std::size_t>(j)]);
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(B);
  const Eigen::MatrixXd& LU = lu.matrixLU();
  Eigen::MatrixXd lower = LU.triangularView<Eigen::StrictlyLower>();
  Eigen::MatrixXd upper = LU.triangularView<Eigen::StrictlyUpper>();
  f->L.fromDense(lower);
  f->U.fromDense(upper);
  f->invDiagU.resize(static_cast<std::size_t>(nq));
  for (int i = 0; i < nq; ++i) {
    if (!(std::isfinite(LU(i, i)) && LU(i, i) != 0.0)) return nullptr;
    f->invDiagU[static_cast<std::size_t>(i)] = 1.0 / LU(i, i);
  }
  // P B = L U: (P y)[p[i]] = y[i].
  const int* p = lu.permutationP().indices().data();
  std::vector<int> source(static_cast<std::size_t>(nq));
  for (int i = 0; i < nq; ++i) source[static_cast<std::size_t>(p[i])] = i;
  f->gather.resize(static_cast<std::size_t>(nq));
  for (int k = 0; k < nq; ++k) {
    f->gather[static_cast<std::size_t>(k)] =
        f->order[static_cast<std::size_t>(source[static_cast<std::size_t>(k)])];
  }
  return f;
}

bool NewtonMatrixSolver::select(double gamma, long& count) {
  if (current_ != nullptr && current_->gamma == gamma) return true;
  for (const auto& f : cache_) {
    if (f->gamma == gamma) {
      current_ = f.get();
      return true;
    }
  }
  auto f = factorize(gamma);
  if (!f) return false;
  if (cache_.size() >= kMaxCachedFactorizations) cache_.clear();  // bounded memory
  cache_.push_back(std::move(f));
  current_ = cache_.back().get();
  ++count;
  return true;
}

void NewtonMatrixSolver::solve(const double* b, double* x) const {
  const Factorization& f = *current_;
  if (!reduced_) {
    Eigen::Map<const Eigen::VectorXd> bb(b, n_);
    Eigen::Map<Eigen::VectorXd> xx(x, n_);
    xx = f.lu->solve(bb);
    return;
  }
  const std::size_t nq = static_cast<std::size_t>(nq_), ns = static_cast<std::size_t>(ns_);
  const double g = f.gamma;
  const double* bq = b;
  const double* bv = b + nq;
  const double* bs = b + 2 * nq;
  double* xq = x;
  double* xv = x + nq;
  double* xs = x + 2 * nq;
  // w = D (b_s + γ F b_q)
  for (std::size_t k = 0; k < ns; ++k) w_[k] = bs[k];
  F_.multiplyAdd(g, bq, w_.data());
  for (std::size_t k = 0; k < ns; ++k) w_[k] *= f.D[k];
  // r = b_v + γ (K b_q + E w)
  for (std::size_t i = 0; i < nq; ++i) r_[i] = bv[i];
  K_.multiplyAdd(g, bq, r_.data());
  E_.multiplyAdd(g, w_.data(), r_.data());
  // S x_v = r: permute, L (unit) forward, U backward, permute back.
  for (std::size_t k = 0; k < nq; ++k) z_[k] = r_[static_cast<std::size_t>(f.gather[k])];
  for (std::size_t i = 0; i < nq; ++i) {
    double s = z_[i];
    for (int p = f.L.start[i]; p < f.L.start[i + 1]; ++p) {
      s -= f.L.value[static_cast<std::size_t>(p)] *
           z_[static_cast<std::size_t>(f.L.index[static_cast<std::size_t>(p)])];
    }
    z_[i] = s;
  }
  for (std::size_t i = nq; i-- > 0;) {
    double s = z_[i];
    for (int p = f.U.start[i]; p < f.U.start[i + 1]; ++p) {
      s -= f.U.value[static_cast<std::size_t>(p)] *
           z_[static_cast<std::size_t>(f.U.index[static_cast<std::size_t>(p)])];
    }
    z_[i] = s * f.invDiagU[i];
  }
  for (std::size_t i = 0; i < nq; ++i) xv[f.order[i]] = z_[i];
  // x_q = b_q + γ x_v, x_s = D (b_s + γ F x_q)
  for (std::size_t i = 0; i < nq; ++i) xq[i] = bq[i] + g * xv[i];
  for (std::size_t k = 0; k < ns; ++k) xs[k] = bs[k];
  F_.multiplyAdd(g, xq, xs);
  for (std::size_t k = 0; k < ns; ++k) xs[k] *= f.D[k];
}

}  // namespace railcosim::dynamics::vehicle
