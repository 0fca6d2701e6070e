#pragma once

#include "fluid_node/core/FluidSpec.hpp"

namespace railcosim::fluid::config {

/// Sampling of the x–t pressure field the standalone mode writes for a wave diagram.
struct WaveDiagramSpec {
  double interval_s = 0.01;  ///< time between rows
  double spacing_m = 5.0;    ///< approximate distance between sampled points along the tunnel
};

/// The fluid node's view of a case: validated, immutable after reading.
struct FluidCase {
  core::FluidSpec spec;
  double t_end_s = 0.0;  ///< run.t_end_s
  double dt_s = 0.0;     ///< run.dt_s (coupling step)
  WaveDiagramSpec wave_diagram;
};

}  // namespace railcosim::fluid::config
