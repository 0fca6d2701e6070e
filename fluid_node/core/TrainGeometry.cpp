#include "fluid_node/core/TrainGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railcosim::fluid::core {
namespace {

double sigma(double eta) {
  return eta * eta * (3.0 - 2.0 * eta);
}
/// ∫_0^η σ.
double sigmaIntegral(double eta) {
  return eta * eta * eta * (1.0 - 0.5 * eta);
}
double clamp01(double v) {
  return std::min(1.0, std::max(0.0, v));
}

}  // namespace

TrainGeometry::TrainGeometry(const TrainSpec& train)
    : area_m2_(train.area_m2),
      perimeter_m_(train.perimeter_m),
      nose_m_(train.nose_length_m),
      tail_m_(train.tail_length_m),
      length_m_(train.length_m()) {
  if (!(nose_m_ > 0.0 && tail_m_ > 0.0 && nose_m_ + tail_m_ <= length_m_)) {
    throw std::invalid_argument("TrainGeometry: nose and tail must be positive and fit the train");
  }
}

double TrainGeometry::area(double s) const {
  if (s <= 0.0 || s >= length_m_) return 0.0;
  if (s < nose_m_) return area_m2_ * sigma(s / nose_m_);
  const double fromTail = length_m_ - s;
  if (fromTail < tail_m_) return area_m2_ * sigma(fromTail / tail_m_);
  return area_m2_;
}

double TrainGeometry::cumulativeVolume(double s) const {
  const double total = area_m2_ * (length_m_ - 0.5 * nose_m_ - 0.5 * tail_m_);
  if (s <= 0.0) return 0.0;
  if (s >= length_m_) return total;
  if (s < nose_m_) return area_m2_ * nose_m_ * sigmaIntegral(s / nose_m_);
  const double fromTail = length_m_ - s;
  if (fromTail < tail_m_) return total - area_m2_ * tail_m_ * sigmaIntegral(fromTail / tail_m_);
  return area_m2_ * (0.5 * nose_m_ + (s - nose_m_));
}

double TrainGeometry::perimeter(double s) const {
  const double a = area(s);
  return a <= 0.0 ? 0.0 : perimeter_m_ * std::sqrt(a / area_m2_);
}

double TrainGeometry::noseFraction(double s) const {
  return sigma(clamp01(s / nose_m_));
}

double TrainGeometry::tailFraction(double s) const {
  return 1.0 - sigma(clamp01((length_m_ - s) / tail_m_));
}

}  // namespace railcosim::fluid::core
