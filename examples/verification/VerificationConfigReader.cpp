#include "examples/verification/VerificationConfigReader.hpp"

#include <algorithm>

#include "common/config/CaseDocument.hpp"
#include "common/config/SharedCaseReader.hpp"

namespace railcosim::verification {
namespace {

Dof6 six(const config::ConfigNode& n, const std::string& key, const config::Bounds& b,
         const Dof6& fallback) {
  const auto v =
      n.getDoubleList(key, b, 6, 6, std::vector<double>(fallback.begin(), fallback.end()));
  Dof6 out{};
  std::copy(v.begin(), v.end(), out.begin());
  return out;
}

}  // namespace

VerificationSettings readVerificationSettings(const std::string& caseText,
                                              const std::string& caseName) {
  const auto doc = config::CaseDocument::fromText(caseText, caseName);
  const auto root = doc.root();
  VerificationSettings s;
  s.bodies = config::SharedCaseReader::read(doc).train.bodyNames();
  const auto v = root.child("verification");
  const Dof6 zero{};
  // Bounds: physical magnitudes of a test problem (mass up to 1e9 kg, forces up to 1e9 N), so
  // every accepted case stays far from overflow in the closed-form solution.
  const config::Bounds magnitude = config::Bounds::between(0.0, 1e9);
  s.mass = six(v, "mass", config::Bounds::aboveUpTo(0.0, 1e9), zero);
  s.damping = six(v, "damping", magnitude, zero);
  s.stiffness = six(v, "stiffness", config::Bounds::between(0.0, 1e12), zero);
  s.addedMass = six(v, "added_mass", magnitude, zero);
  s.addedDamping = six(v, "added_damping", magnitude, zero);
  s.addedStiffness = six(v, "added_stiffness", config::Bounds::between(0.0, 1e12), zero);
  s.forcingAmplitude = six(v, "forcing_amplitude", config::Bounds::between(-1e9, 1e9), zero);
  s.forcingFrequency_hz = v.getDouble("forcing_frequency_hz", config::Bounds::aboveUpTo(0.0, 1e4));
  s.bodyFrequencyStep =
      v.getDouble("body_frequency_step", config::Bounds::between(0.0, 10.0), 0.25);
  v.finish();
  return s;
}

}  // namespace railcosim::verification
