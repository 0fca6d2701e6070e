#pragma once

#include <iosfwd>
#include <string>

#include "dynamics_node/core/track/IrregularitySample.hpp"

namespace railcosim::dynamics::io {

/// CSV form of an irregularity sample: header `x_m,vertical_m,alignment_m,crosslevel_m,gauge_m`
/// then one row per position, x strictly increasing with uniform spacing (relative tolerance
/// 1e-6); values in m with the signs of Component. Read samples are not periodic; their slopes
/// are estimated by central differences (one-sided at the ends,
/// track::IrregularitySample::measured).
class IrregularityCsv {
 public:
  static constexpr const char* kHeader = "x_m,vertical_m,alignment_m,crosslevel_m,gauge_m";
  /// Throws std::invalid_argument naming the file, line and field.
  static track::IrregularitySample read(const std::string& path);
  static track::IrregularitySample read(std::istream& in, const std::string& name);
  static void write(const track::IrregularitySample& s, std::ostream& out);
};

}  // namespace railcosim::dynamics::io
