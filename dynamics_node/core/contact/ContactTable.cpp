#include "dynamics_node/core/contact/ContactTable.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace railcosim::dynamics::contact {
namespace {

constexpr double kFarAway_m = 1.0;  // clearance stored where no rail lies under the slot
// Lateral curvature sums at or below zero (conformal or boundary points) are raised to this
// fraction of the longitudinal one so that Hertz stays defined (docs/contact.md §4).
constexpr double kMinCurvatureRatio = 0.005;

// Fritsch–Carlson slope at an interior node of uniform data (harmonic mean, 0 at extrema).
double pchipSlope(double d0, double d1) {
  if (d0 * d1 <= 0.0) return 0.0;
  return 2.0 / (1.0 / d0 + 1.0 / d1);
}

}  // namespace

void ContactTableGrid::validate() const {
  if (!(yMax_mm > 0.0 && yMax_mm <= 40.0)) {
    throw std::invalid_argument("contact table: yMax_mm must be in (0, 40]");
  }
  if (!(yStep_mm > 0.0 && yStep_mm <= yMax_mm)) {
    throw std::invalid_argument("contact table: yStep_mm must be in (0, yMax_mm]");
  }
  if (!(rollMax_rad > 0.0 && rollMax_rad <= 0.1)) {
    throw std::invalid_argument("contact table: rollMax_rad must be in (0, 0.1]");
  }
  if (rollNodes < 3 || rollNodes % 2 == 0) {
    throw std::invalid_argument("contact table: rollNodes must be odd and >= 3");
  }
}

ContactTable::ContactTable(const ContactGeometry& geometry, const ElasticMaterial& material,
                           const ContactTableGrid& grid)
    : grid_(grid), material_(material) {
  grid_.validate();
  r0_m_ = geometry.params().r0_mm * 1e-3;
  const int half = static_cast<int>(std::lround(grid_.yMax_mm / grid_.yStep_mm));
  nY_ = 2 * half + 1;
  rollN_ = grid_.rollNodes;
  yStep_m_ = grid_.yMax_mm / half * 1e-3;
  yMin_m_ = -half * yStep_m_;
  rollStep_ = 2.0 * grid_.rollMax_rad / (rollN_ - 1);
  rollMin_ = -grid_.rollMax_rad;
  value_.assign(static_cast<std::size_t>(2) * rollN_ * nY_ * kSlots * kNQ, 0.0);
  slope_.assign(value_.size(), 0.0);
  rollSlope_.assign(value_.size(), 0.0);
  // The two sides' nodes are independent (const geometry, disjoint parts of the table): the
  // right side is built on a second thread, the same values as one after the other (this build
  // is most of the dynamics node's start-up, docs/performance.md).
  auto buildSide = [&](int side) {
    for (int j = 0; j < rollN_; ++j) {
      const double roll = rollMin_ + j * rollStep_;
      for (int i = 0; i < nY_; ++i) {
        // Node abscissa is the lateral position of the wheel bottom, y + r0 sin(roll): the
        // contact point then depends on roll only through the small wheel tilt.
        const double y_mm = (yMin_m_ + i * yStep_m_ - r0_m_ * std::sin(roll)) * 1e3;
        // Each side's table is in its outward frame: the right side sees (−y, −roll).
        const SideContacts sc =
            side == 0 ? geometry.left(y_mm, roll) : geometry.right(-y_mm, -roll);
        fillNode(side, j, i, sc);
      }
    }
  };
  std::exception_ptr rightFailure;
  std::thread right([&] {
    try {
      buildSide(1);
    } catch (...) {
      rightFailure = std::current_exception();
    }
  });
  std::exception_ptr leftFailure;
  try {
    buildSide(0);
  } catch (...) {
    leftFailure = std::current_exception();
  }
  right.join();
  if (leftFailure) std::rethrow_exception(leftFailure);
  if (rightFailure) std::rethrow_exception(rightFailure);
  computeSlopes();
}

ContactTable::ContactTable(ContactTableData data) : grid_(data.grid), material_(data.material) {
  grid_.validate();
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("contact table data: ") + what);
  };
  require(data.quantities == kNQ, "another number of quantities per slot");
  require(data.yNodes >= 2 && data.yNodes <= 100000, "y nodes out of range");
  require(data.rollNodes == grid_.rollNodes &&
              data.yNodes == 2 * std::lround(grid_.yMax_mm / grid_.yStep_mm) + 1,
          "node counts differ from the grid");
  require(std::isfinite(data.r0_m) && data.r0_m > 0.0, "r0 not positive");
  require(std::isfinite(data.yMin_m) && std::isfinite(data.yStep_m) && data.yStep_m > 0.0 &&
              std::isfinite(data.rollMin_rad) && std::isfinite(data.rollStep_rad) &&
              data.rollStep_rad > 0.0,
          "grid origin or steps not finite and positive");
  const std::size_t n = static_cast<std::size_t>(2) * data.rollNodes * data.yNodes * kSlots * kNQ;
  require(data.value.size() == n && data.slope.size() == n && data.rollSlope.size() == n,
          "array sizes do not match the grid");
  r0_m_ = data.r0_m;
  nY_ = data.yNodes;
  rollN_ = data.rollNodes;
  yMin_m_ = data.yMin_m;
  yStep_m_ = data.yStep_m;
  rollMin_ = data.rollMin_rad;
  rollStep_ = data.rollStep_rad;
  value_ = std::move(data.value);
  slope_ = std::move(data.slope);
  rollSlope_ = std::move(data.rollSlope);
}

ContactTableData ContactTable::data() const {
  ContactTableData d;
  d.grid = grid_;
  d.material = material_;
  d.r0_m = r0_m_;
  d.yNodes = nY_;
  d.rollNodes = rollN_;
  d.quantities = kNQ;
  d.yMin_m = yMin_m_;
  d.yStep_m = yStep_m_;
  d.rollMin_rad = rollMin_;
  d.rollStep_rad = rollStep_;
  d.value = value_;
  d.slope = slope_;
  d.rollSlope = rollSlope_;
  return d;
}

void ContactTable::fillNode(int side, int roll, int y, const SideContacts& sc) {
  for (int k = 0; k < kSlots; ++k) {
    double* v = &value_[index(side, roll, y, k)];
    const SideContact& c = sc.slot[k];
    if (!std::isfinite(c.clearance_mm)) {
      v[kClearance] = kFarAway_m;
      v[kWeight] = 0.0;
      // Keep the other entries from the neighbour in y (filled in computeSlopes) for continuity.
      v[kRadius] = r0_m_;
      continue;
    }
    v[kClearance] = c.clearance_mm * 1e-3;
    v[kWeight] = c.active ? 1.0 : 0.0;
    v[kY] = c.yContact_mm * 1e-3;
    v[kZ] = c.zContact_mm * 1e-3;
    v[kGamma] = c.gamma_rad;
    v[kRadius] = c.radius_mm * 1e-3;
    v[kSWheel] = c.sWheel_mm * 1e-3;
    v[kSRail] = c.sRail_mm * 1e-3;
    const double A = c.curvatureSumA_1pmm() * 1e3;
    const double B = std::max(c.curvatureSumB_1pmm() * 1e3, kMinCurvatureRatio * A);
    const auto h = HertzContact::constants(A, B, material_.contactModulus_Pa());
    v[kStiffness] = h.stiffness;
    v[kACoef] = h.aCoef;
    v[kBCoef] = h.bCoef;
    const auto kc = KalkerCoefficients::at(h.aCoef / h.bCoef, material_.poisson);
    v[kC11] = kc.c11;
    v[kC22] = kc.c22;
    v[kC23] = kc.c23;
    v[kC33] = kc.c33;
    v[kCurvA] = A;
    v[kCurvB] = B;
  }
}

void ContactTable::computeSlopes() {
  for (int side = 0; side < 2; ++side) {
    for (int j = 0; j < rollN_; ++j) {
      for (int k = 0; k < kSlots; ++k) {
        // Slots without any rail underneath copy their neighbour's geometry (weight stays 0).
        for (int i = 1; i < nY_; ++i) {
          double* v = &value_[index(side, j, i, k)];
          const double* prev = &value_[index(side, j, i - 1, k)];
          if (v[kClearance] >= kFarAway_m && v[kStiffness] == 0.0) {
            for (int q = kY; q < kNQ; ++q) v[q] = prev[q];
          }
        }
        for (int i = nY_ - 2; i >= 0; --i) {
          double* v = &value_[index(side, j, i, k)];
          const double* next = &value_[index(side, j, i + 1, k)];
          if (v[kClearance] >= kFarAway_m && v[kStiffness] == 0.0) {
            for (int q = kY; q < kNQ; ++q) v[q] = next[q];
          }
        }
        for (int q = 0; q < kNQ; ++q) {
          for (int i = 0; i < nY_; ++i) {
            const double vi = value_[index(side, j, i, k) + q];
            const double vm = i > 0 ? value_[index(side, j, i - 1, k) + q] : vi;
            const double vp = i + 1 < nY_ ? value_[index(side, j, i + 1, k) + q] : vi;
            double s;
            if (q == kWeight) {
              s = 0.0;  // weight is interpolated linearly
            } else if (i == 0) {
              s = vp - vi;
            } else if (i + 1 == nY_) {
              s = vi - vm;
            } else {
              s = pchipSlope(vi - vm, vp - vi);
            }
            slope_[index(side, j, i, k) + q] = s;
          }
        }
      }
    }
  }
  // Roll slopes, after all rows are complete.
  for (int side = 0; side < 2; ++side) {
    for (int j = 0; j < rollN_; ++j) {
      for (int i = 0; i < nY_; ++i) {
        for (int k = 0; k < kSlots; ++k) {
          for (int q = 0; q < kNQ; ++q) {
            const double vi = value_[index(side, j, i, k) + q];
            const double vm = j > 0 ? value_[index(side, j - 1, i, k) + q] : vi;
            const double vp = j + 1 < rollN_ ? value_[index(side, j + 1, i, k) + q] : vi;
            double s;
            if (q == kWeight) {
              s = 0.0;
            } else if (j == 0) {
              s = vp - vi;
            } else if (j + 1 == rollN_) {
              s = vi - vm;
            } else {
              s = pchipSlope(vi - vm, vp - vi);
            }
            rollSlope_[index(side, j, i, k) + q] = s;
          }
        }
      }
    }
  }
}

void ContactTable::lookup(Side side, double y_m, double roll_rad,
                          std::array<SlotState, kSlots>& out, double gapOffset_m,
                          double skipAbove_m, bool forcesOnly) const {
  if (!std::isfinite(y_m) || !std::isfinite(roll_rad)) {
    // A diverged state (NaN/inf) must not become a table index (undefined behaviour).
    throw std::runtime_error(
        "wheel-rail contact: non-finite wheelset lateral displacement or "
        "roll (the vehicle state diverged)");
  }
  const int s = static_cast<int>(side);
  const double yOut = s == 0 ? y_m : -y_m;
  const double rollOut = s == 0 ? roll_rad : -roll_rad;
  // Clamp to the table (outside it the edge values hold; docs/contact.md §3).
  const double yBottom = yOut + r0_m_ * std::sin(rollOut);
  const double fy = std::clamp((yBottom - yMin_m_) / yStep_m_, 0.0, static_cast<double>(nY_ - 1));
  const double fr =
      std::clamp((rollOut - rollMin_) / rollStep_, 0.0, static_cast<double>(rollN_ - 1));
  const int i = std::min(static_cast<int>(fy), nY_ - 2);
  const int j = std::min(static_cast<int>(fr), rollN_ - 2);
  const double t = fy - i, u = fr - j;
  // Cubic Hermite basis on [i, i+1].
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2,
               h11 = t3 - t2;
  const double u2 = u * u, u3 = u2 * u;
  const double g00 = 2 * u3 - 3 * u2 + 1, g10 = u3 - 2 * u2 + u, g01 = -2 * u3 + 3 * u2,
               g11 = u3 - u2;
  auto interp = [&](int k, int q) {
    const std::size_t a0 = index(s, j, i, k) + q, a1 = index(s, j, i + 1, k) + q;
    const std::size_t b0 = index(s, j + 1, i, k) + q, b1 = index(s, j + 1, i + 1, k) + q;
    const double va = h00 * value_[a0] + h10 * slope_[a0] + h01 * value_[a1] + h11 * slope_[a1];
    const double vb = h00 * value_[b0] + h10 * slope_[b0] + h01 * value_[b1] + h11 * slope_[b1];
    const double sa = (1.0 - t) * rollSlope_[a0] + t * rollSlope_[a1];
    const double sb = (1.0 - t) * rollSlope_[b0] + t * rollSlope_[b1];
    return g00 * va + g10 * sa + g01 * vb + g11 * sb;
  };
  auto linear = [&](int k, int q) {
    const std::size_t a0 = index(s, j, i, k) + q, a1 = index(s, j, i + 1, k) + q;
    const std::size_t b0 = index(s, j + 1, i, k) + q, b1 = index(s, j + 1, i + 1, k) + q;
    return (1.0 - u) * ((1.0 - t) * value_[a0] + t * value_[a1]) +
           u * ((1.0 - t) * value_[b0] + t * value_[b1]);
  };
  for (int k = 0; k < kSlots; ++k) {
    SlotState& o = out[static_cast<std::size_t>(k)];
    o.clearance_m = interp(k, kClearance);
    o.weight = linear(k, kWeight);
    o.filled = false;
    if (o.clearance_m + gapOffset_m > skipAbove_m || o.weight <= 0.0) continue;
    o.filled = true;
    o.yContact_m = interp(k, kY);
    o.zContact_m = interp(k, kZ);
    o.gamma_rad = interp(k, kGamma);
    o.radius_m = interp(k, kRadius);
    o.stiffness = interp(k, kStiffness);
    o.aCoef = interp(k, kACoef);
    o.bCoef = interp(k, kBCoef);
    o.kalker = {interp(k, kC11), interp(k, kC22), interp(k, kC23), interp(k, kC33)};
    if (forcesOnly) {
      o.sWheel_m = o.sRail_m = o.curvatureSumA_1pm = o.curvatureSumB_1pm = 0.0;
      continue;
    }
    o.sWheel_m = interp(k, kSWheel);
    o.sRail_m = interp(k, kSRail);
    o.curvatureSumA_1pm = interp(k, kCurvA);
    o.curvatureSumB_1pm = interp(k, kCurvB);
  }
}

}  // namespace railcosim::dynamics::contact
