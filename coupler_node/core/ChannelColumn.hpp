#pragma once

#include <string>

namespace railcosim::coupler::core {

/// A channel column of timeseries.csv.
struct ChannelColumn {
  std::string name;  ///< column name (node prefix added by the caller where names clash)
  std::string unit;
  std::string node;
};

}  // namespace railcosim::coupler::core
