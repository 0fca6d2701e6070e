#include "dynamics_node/core/vehicle/ButterworthLowPass.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace railcosim::dynamics::vehicle {

ButterworthLowPass::ButterworthLowPass(double cutoff_Hz, double dt_s, int order) {
  if (!applies(cutoff_Hz, dt_s)) {
    throw std::invalid_argument(
        "ButterworthLowPass: the cut-off must lie between 0 and the "
        "Nyquist frequency 0.5/dt");
  }
  if (order != 2 && order != 4) throw std::invalid_argument("ButterworthLowPass: order 2 or 4");
  count_ = static_cast<std::size_t>(order / 2);
  const double pi = std::acos(-1.0);
  // Pre-warped analogue cut-off: s = (2/dt)(1 - z^-1)/(1 + z^-1) maps Ω = (2/dt) tan(ω dt / 2).
  const double k = std::tan(pi * cutoff_Hz * dt_s);  // Ω_c dt / 2
  for (std::size_t i = 0; i < count_; ++i) {
    // H(s) = Ω_c² / (s² + (Ω_c/Q) s + Ω_c²) through the bilinear transform.
    const double invQ =
        order == 2 ? std::sqrt(2.0)
                   : 2.0 * std::sin((2.0 * static_cast<double>(i) + 1.0) * pi / (2.0 * order));
    const double a0 = 1.0 + invQ * k + k * k;
    Section& s = sections_[i];
    s.b0 = k * k / a0;
    s.b1 = 2.0 * k * k / a0;
    s.b2 = k * k / a0;
    s.a1 = 2.0 * (k * k - 1.0) / a0;
    s.a2 = (1.0 - invQ * k + k * k) / a0;
  }
}

double ButterworthLowPass::add(double x) {
  if (!started_) {
    started_ = true;
    // Steady state of each section for a constant input x (unit DC gain: output x).
    for (std::size_t i = 0; i < count_; ++i) {
      Section& s = sections_[i];
      s.s2 = s.b2 * x - s.a2 * x;
      s.s1 = s.b1 * x - s.a1 * x + s.s2;
    }
  }
  double v = x;
  for (std::size_t i = 0; i < count_; ++i) {
    Section& s = sections_[i];
    const double y = s.b0 * v + s.s1;
    s.s1 = s.b1 * v - s.a1 * y + s.s2;
    s.s2 = s.b2 * v - s.a2 * y;
    v = y;
  }
  return v;
}

void ButterworthLowPass::saveState(core::StateWriter& out, const std::string& name) const {
  out.put(name, std::vector<double>{started_ ? 1.0 : 0.0, sections_[0].s1, sections_[0].s2,
                                    sections_[1].s1, sections_[1].s2});
}

void ButterworthLowPass::restoreState(core::StateReader& in, const std::string& name) {
  const std::vector<double> v = in.numbers(name, 5);
  started_ = v[0] != 0.0;
  sections_[0].s1 = v[1];
  sections_[0].s2 = v[2];
  sections_[1].s1 = v[3];
  sections_[1].s2 = v[4];
}

}  // namespace railcosim::dynamics::vehicle
