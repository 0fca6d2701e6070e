#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "dynamics_node/core/track/IrregularityGenerator.hpp"
#include "dynamics_node/core/track/IrregularitySample.hpp"
#include "dynamics_node/core/vehicle/DynamicsSettings.hpp"
#include "dynamics_node/core/vehicle/TrainSpec.hpp"

namespace railcosim::dynamics::config {

/// Where the track irregularity comes from (`dynamics.irregularity`).
struct IrregularitySpec {
  enum class Source { None, Spectrum, Csv };
  Source source = Source::Spectrum;
  std::string spectrum = "china-ballastless";
  track::GenerationParams generation;
  std::string file;  ///< CSV path (resolved against the case file)
  /// Source::Csv: the file's content, read and validated by the case reader.
  std::optional<track::IrregularitySample> csvSample;
  double scale = 1.0;  ///< factor on all components (0: ideal track)
  /// false: vertical irregularities only (vertical profile and cross-level; alignment and gauge
  /// zero), the paper's "vertical track irregularities" cases (§4.2).
  bool lateral = true;
};

/// The validated dynamics part of a case: train, vehicle, wheel–rail, irregularity, settings,
/// and the run window for standalone mode.
struct DynamicsCase {
  vehicle::TrainSpec train;
  vehicle::DynamicsSettings settings;
  IrregularitySpec irregularity;
  double t_end_s = 0.0;
  double dt_s = 0.0;
  std::string vehicleFile;  ///< resolved path
};

}  // namespace railcosim::dynamics::config
