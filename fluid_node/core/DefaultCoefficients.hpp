#pragma once

#include <cstddef>

#include "fluid_node/core/FluidSpec.hpp"

namespace railcosim::fluid::core {

/// Default quasi-steady coefficients of car k of n (0 = head car), for a CRH3/ICE3-class
/// streamlined train in still air. Each value and its source is listed in docs/fluid.md; the
/// case files repeat them with their sources. Head car: downforce, tail car: lift (paper §4.1,
/// Figs. 13–14; references.md "Quasi-steady loads").
CarAeroCoefficients defaultCoefficients(std::size_t k, std::size_t n);

}  // namespace railcosim::fluid::core
