#include "fluid_node/core/UnsteadyFriction.hpp"

#include <cmath>
#include <stdexcept>

namespace railcosim::fluid::core {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kShortest_s = 1e-4;  // nodes for rates 1/kLongest … 1/kShortest, 1 decade margin
constexpr double kLongest_s = 1e3;
constexpr int kNodesPerDecade = 2;

}  // namespace

UnsteadyFriction::UnsteadyFriction(double d, double nu, double re)
    : diameter_m_(d), timeScale_s_(d * d / (4.0 * nu)) {
  if (!(d > 0.0 && nu > 0.0 && re > 2000.0)) {
    throw std::invalid_argument("UnsteadyFriction: needs D > 0, ν > 0 and turbulent Re > 2000");
  }
  const double kappa = std::log10(15.29 / std::pow(re, 0.0567));
  cStar_ = 12.86 / std::pow(re, kappa);
  aStar_ = 1.0 / (2.0 * std::sqrt(kPi));
  // 1/√t' = (1/√π) ∫ e^(y/2) exp(−e^y t') dy; trapezoid in y with step hy over the rates
  // x = e^y (in 1/t' units) that matter for t between kShortest and kLongest.
  const double hy = std::log(10.0) / kNodesPerDecade;
  const double yLo = std::log(timeScale_s_ / kLongest_s) - std::log(10.0);
  const double yHi = std::log(timeScale_s_ / kShortest_s) + std::log(10.0);
  for (double y = yLo; y <= yHi + 1e-9; y += hy) {
    weight_.push_back(aStar_ * hy * std::exp(0.5 * y) / std::sqrt(kPi));
    rate_.push_back((std::exp(y) + 1.0 / cStar_) / timeScale_s_);
  }
  // The slow tail below the first node, ∫₀^xb x^(−½) e^(−x t') dx ≈ 2√xb·e^(−xb t'/3) (its
  // first two Taylor terms in xb·t'), xb = e^(yLo − hy/2): one more node instead of decades.
  const double xb = std::exp(yLo - 0.5 * hy);
  weight_.push_back(aStar_ * 2.0 * std::sqrt(xb) / std::sqrt(kPi));
  rate_.push_back((xb / 3.0 + 1.0 / cStar_) / timeScale_s_);
  decay_.assign(rate_.size(), 1.0);
  gain_.assign(rate_.size(), 0.0);
}

double UnsteadyFriction::weight(double t) const {
  const double tp = t / timeScale_s_;
  return aStar_ * std::exp(-tp / cStar_) / std::sqrt(tp);
}

double UnsteadyFriction::weightApprox(double t) const {
  double w = 0.0;
  for (std::size_t k = 0; k < rate_.size(); ++k) w += weight_[k] * std::exp(-rate_[k] * t);
  return w;
}

double UnsteadyFriction::shearStress(const double* z, double mu) const {
  double s = 0.0;
  for (std::size_t k = 0; k < rate_.size(); ++k) s += weight_[k] * z[k];
  return 4.0 * mu / diameter_m_ * s;
}

void UnsteadyFriction::prepare(double h) {
  for (std::size_t k = 0; k < rate_.size(); ++k) {
    const double bh = rate_[k] * h;
    decay_[k] = std::exp(-bh);
    gain_[k] = bh > 1e-8 ? (1.0 - decay_[k]) / bh : 1.0 - 0.5 * bh;
  }
}

void UnsteadyFriction::update(double* z, double du) const {
  for (std::size_t k = 0; k < rate_.size(); ++k) z[k] = decay_[k] * z[k] + gain_[k] * du;
}

void UnsteadyFriction::updateCells(double* z, const double* du, double* tau, std::size_t n,
                                   double mu) const {
  const double scale = 4.0 * mu / diameter_m_;
  for (std::size_t i = 0; i < n; ++i) tau[i] = 0.0;
  for (std::size_t k = 0; k < rate_.size(); ++k) {
    double* zk = z + k * n;
    const double d = decay_[k], g = gain_[k], w = weight_[k] * scale;
    for (std::size_t i = 0; i < n; ++i) {
      zk[i] = d * zk[i] + g * du[i];
      tau[i] += w * zk[i];
    }
  }
}

double UnsteadyFriction::shearStressOfCell(const double* z, std::size_t i, std::size_t n,
                                           double mu) const {
  double s = 0.0;
  for (std::size_t k = 0; k < rate_.size(); ++k) s += weight_[k] * z[k * n + i];
  return 4.0 * mu / diameter_m_ * s;
}

}  // namespace railcosim::fluid::core
