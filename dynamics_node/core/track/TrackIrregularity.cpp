#include "dynamics_node/core/track/TrackIrregularity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railcosim::dynamics::track {

TrackIrregularity::TrackIrregularity(IrregularitySample sample) : s_(std::move(sample)) {
  if (s_.size() < 2 || !(s_.dx_m > 0.0)) {
    throw std::invalid_argument("track irregularity: needs at least 2 samples and dx > 0");
  }
  for (int c = 0; c < 4; ++c) {
    if (s_.value[static_cast<std::size_t>(c)].size() != s_.size() ||
        s_.slope[static_cast<std::size_t>(c)].size() != s_.size()) {
      throw std::invalid_argument("track irregularity: components of different lengths");
    }
  }
  length_m_ = s_.periodic ? s_.size() * s_.dx_m : (s_.size() - 1) * s_.dx_m;
}

bool TrackIrregularity::covers(double x) const {
  return s_.periodic || (x >= s_.x0_m && x <= s_.x0_m + length_m_);
}

double TrackIrregularity::component(Component c, double x, double* slope) const {
  const auto& v = s_.value[static_cast<std::size_t>(c)];
  const auto& d = s_.slope[static_cast<std::size_t>(c)];
  const std::size_t n = s_.size();
  double u = (x - s_.x0_m) / s_.dx_m;
  std::size_t i0, i1;
  if (s_.periodic) {
    u = std::fmod(u, static_cast<double>(n));
    if (u < 0.0) u += static_cast<double>(n);
    i0 = std::min(static_cast<std::size_t>(u), n - 1);
    i1 = (i0 + 1) % n;
  } else {
    u = std::clamp(u, 0.0, static_cast<double>(n - 1));
    i0 = std::min(static_cast<std::size_t>(u), n - 2);
    i1 = i0 + 1;
  }
  const double t = u - static_cast<double>(i0), h = s_.dx_m;
  const double t2 = t * t, t3 = t2 * t;
  const double val = (2 * t3 - 3 * t2 + 1) * v[i0] + (t3 - 2 * t2 + t) * h * d[i0] +
                     (-2 * t3 + 3 * t2) * v[i1] + (t3 - t2) * h * d[i1];
  if (slope) {
    *slope = ((6 * t2 - 6 * t) * v[i0] + (-6 * t2 + 6 * t) * v[i1]) / h +
             (3 * t2 - 4 * t + 1) * d[i0] + (3 * t2 - 2 * t) * d[i1];
  }
  return val;
}

RailIrregularity TrackIrregularity::at(double x) const {
  double dv, da, dc, dg;
  const double v = component(Component::Vertical, x, &dv);
  const double a = component(Component::Alignment, x, &da);
  const double c = component(Component::CrossLevel, x, &dc);
  const double g = component(Component::Gauge, x, &dg);
  RailIrregularity r;
  r.zLeft_m = v + 0.5 * c;
  r.zRight_m = v - 0.5 * c;
  r.yLeft_m = a + 0.5 * g;
  r.yRight_m = a - 0.5 * g;
  r.dzLeft = dv + 0.5 * dc;
  r.dzRight = dv - 0.5 * dc;
  r.dyLeft = da + 0.5 * dg;
  r.dyRight = da - 0.5 * dg;
  return r;
}

}  // namespace railcosim::dynamics::track
