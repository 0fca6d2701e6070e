#pragma once

#include "dynamics_node/core/track/SlabTrackParams.hpp"

namespace railcosim::dynamics::vehicle {

/// What the wheels run on (`dynamics.track`; docs/track.md §8).
enum class TrackModel {
  Rigid,  ///< rails fixed in space (only the irregularities move them)
  Slab    ///< a moving slab-track section under every wheel (rail, pad, slab, support)
};

struct TrackSpec {
  TrackModel model = TrackModel::Rigid;
  track::SlabTrackParams slab;  ///< used when model == Slab
  double fitBand_Hz = 200.0;    ///< band over which the section reproduces the track receptance
};

}  // namespace railcosim::dynamics::vehicle
