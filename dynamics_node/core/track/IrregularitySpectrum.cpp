#include "dynamics_node/core/track/IrregularitySpectrum.hpp"

namespace railcosim::dynamics::track {

const char* componentName(Component c) {
  switch (c) {
    case Component::Vertical:
      return "vertical";
    case Component::Alignment:
      return "alignment";
    case Component::CrossLevel:
      return "crosslevel";
    case Component::Gauge:
      return "gauge";
  }
  return "?";
}

}  // namespace railcosim::dynamics::track
