#include "dynamics_node/core/contact/ContactTableKey.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#if defined(__GLIBC__)
#include <gnu/libc-version.h>
#endif

#include "common/core/Checksum.hpp"
#include "dynamics_node/core/contact/ContactSourcesDigest.hpp"  // generated (core/CMakeLists.txt)

namespace railcosim::dynamics::contact {
namespace {

class Inputs {
 public:
  void text(const char* label, const std::string& value) {
    raw(label, std::strlen(label) + 1);
    const std::uint64_t n = value.size();
    raw(&n, sizeof n);
    bytes_.append(value);
  }
  void number(const char* label, double value) {
    raw(label, std::strlen(label) + 1);
    raw(&value, sizeof value);
  }
  void integer(const char* label, std::int64_t value) {
    raw(label, std::strlen(label) + 1);
    raw(&value, sizeof value);
  }
  void profile(const char* label, const profiles::Profile& p) {
    text(label, p.name());
    const double lo = p.sMin_mm(), hi = p.sMax_mm();
    number("s_min_mm", lo);
    number("s_max_mm", hi);
    const double width = hi - lo;
    const auto n = std::isfinite(width) && width > 0.0
                       ? static_cast<std::int64_t>(width / ContactTableKey::kProfileSample_mm) + 1
                       : 0;
    integer("samples", n + 1);
    for (std::int64_t i = 0; i <= n; ++i) {
      // The last sample is the end of the range itself.
      const double s =
          i == n ? hi
                 : std::min(hi, lo + static_cast<double>(i) * ContactTableKey::kProfileSample_mm);
      const profiles::ProfilePoint q = p.evaluate(s);
      raw(&q.z_mm, sizeof q.z_mm);
      raw(&q.dz, sizeof q.dz);
      raw(&q.d2z_mm, sizeof q.d2z_mm);
    }
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void raw(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  std::string bytes_;
};

std::string buildIdentity() {
  std::string id;
#if defined(__VERSION__)
  id += __VERSION__;
#endif
#if defined(__GLIBC__)
  id += std::string(" glibc ") + gnu_get_libc_version();
#endif
#if defined(__FAST_MATH__)
  id += " fast-math";
#endif
#if defined(__FMA__)
  id += " fma";
#endif
#if defined(__AVX2__)
  id += " avx2";
#endif
#if defined(__AVX512F__)
  id += " avx512f";
#endif
  // glibc's libm picks FMA / AVX2 variants of sin, atan2, exp … at run time by the CPU, so a
  // cache folder shared between machines must not mix their tables.
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
  id += " cpu";
  if (__builtin_cpu_supports("fma")) id += " fma";
  if (__builtin_cpu_supports("avx2")) id += " avx2";
  if (__builtin_cpu_supports("avx512f")) id += " avx512f";
#endif
  return id;
}

}  // namespace

std::string ContactTableKey::inputs(const ContactGeometry& geometry,
                                    const ElasticMaterial& material, const ContactTableGrid& grid) {
  Inputs in;
  in.text("table", "railcosim contact table");
  in.integer("algorithm_version", ContactTable::kAlgorithmVersion);
  in.integer("slots", ContactTable::kSlots);
  in.text("sources", RAILCOSIM_CONTACT_SOURCES_DIGEST);
  in.text("build", buildIdentity());
  // Structured bindings name every field: a new field in one of these structs stops the build
  // here until it is hashed (a missed input would give a stale table silently).
  const auto& [gauge, gaugeDepth, flangeBack, tapingOffset, r0, inclination, flangeSplit,
               searchStep, wheelSearchMin, twoPointTolerance] = geometry.params();
  in.number("gauge_mm", gauge);
  in.number("gauge_depth_mm", gaugeDepth);
  in.number("flange_back_mm", flangeBack);
  in.number("taping_offset_mm", tapingOffset);
  in.number("r0_mm", r0);
  in.number("inclination_rad", inclination);
  in.number("flange_split_mm", flangeSplit);
  in.number("search_step_mm", searchStep);
  in.number("wheel_search_min_mm", wheelSearchMin);
  in.number("two_point_tolerance_mm", twoPointTolerance);
  const auto& [youngsModulus, poisson] = material;
  in.number("youngs_modulus_Pa", youngsModulus);
  in.number("poisson", poisson);
  const auto& [yMax, yStep, rollMax, rollNodes] = grid;
  in.number("y_max_mm", yMax);
  in.number("y_step_mm", yStep);
  in.number("roll_max_rad", rollMax);
  in.integer("roll_nodes", rollNodes);
  in.profile("left_wheel", geometry.leftWheel());
  in.profile("left_rail", geometry.leftRail());
  // The usual case is one profile object for both sides (WheelRailSetup): the same object is
  // the same curve, so it is named as such instead of sampled twice.
  if (&geometry.rightWheel() == &geometry.leftWheel()) {
    in.text("right_wheel", "the left wheel");
  } else {
    in.profile("right_wheel", geometry.rightWheel());
  }
  if (&geometry.rightRail() == &geometry.leftRail()) {
    in.text("right_rail", "the left rail");
  } else {
    in.profile("right_rail", geometry.rightRail());
  }
  return in.bytes();
}

std::string ContactTableKey::of(const ContactGeometry& geometry, const ElasticMaterial& material,
                                const ContactTableGrid& grid) {
  const std::string bytes = inputs(geometry, material, grid);
  // Two lanes with different offset bases: 128 bits, so that an accidental collision between
  // two input sets (which would read the wrong table) is out of the question.
  const std::uint64_t a = core::checksum64(bytes);
  const std::uint64_t b = core::checksum64(bytes, 0x6c62272e07bb0142ull);
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return hex;
}

}  // namespace railcosim::dynamics::contact
