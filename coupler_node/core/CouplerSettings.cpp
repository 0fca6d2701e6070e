#include "coupler_node/core/CouplerSettings.hpp"

#include <cmath>

namespace railcosim::coupler::core {

unsigned CouplerSettings::steps() const {
  return static_cast<unsigned>(std::llround(t_end_s / dt_s));
}

std::string toString(CouplingMode m) {
  switch (m) {
    case CouplingMode::None:
      return "none";
    case CouplingMode::OneWay:
      return "one_way";
    case CouplingMode::Explicit:
      return "explicit";
    case CouplingMode::Implicit:
      return "implicit";
  }
  return "?";
}

std::string toString(SchemeKind s) {
  return s == SchemeKind::Serial ? "serial" : "parallel";
}

std::string toString(AccelerationKind a) {
  switch (a) {
    case AccelerationKind::Constant:
      return "constant";
    case AccelerationKind::Aitken:
      return "aitken";
    case AccelerationKind::IqnIls:
      return "iqn_ils";
  }
  return "?";
}

std::string toString(PredictorKind p) {
  switch (p) {
    case PredictorKind::Constant:
      return "constant";
    case PredictorKind::Linear:
      return "linear";
    case PredictorKind::Quadratic:
      return "quadratic";
  }
  return "?";
}

}  // namespace railcosim::coupler::core
