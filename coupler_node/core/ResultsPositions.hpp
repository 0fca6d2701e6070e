#pragma once

#include <cstdint>

namespace railcosim::coupler::core {

/// Where each CSV file of the results folder ended at a checkpoint (bytes).
struct ResultsPositions {
  std::uint64_t timeseries = 0, iterations = 0, residuals = 0;
};

}  // namespace railcosim::coupler::core
