#pragma once

#include <memory>

#include "common/config/CaseDocument.hpp"
#include "common/core/CoupledModel.hpp"
#include "dynamics_node/config/DynamicsCase.hpp"
#include "dynamics_node/core/track/TrackIrregularity.hpp"
#include "dynamics_node/core/vehicle/TrainDynamicsModel.hpp"

namespace railcosim::dynamics::app {

/// The track irregularity a case asks for (generated from its spectrum and seed, read from its
/// CSV, or none), scaled by irregularity.scale. Null for source none or scale 0.
std::shared_ptr<const track::TrackIrregularity> makeIrregularity(
    const config::IrregularitySpec& spec);

/// The wheel–rail contact objects of a case, the contact table read from the start-up cache
/// (io::ContactTableCache in the folder of RAILCOSIM_CACHE_DIR, docs/contact.md §3) or built and
/// stored there; what happened goes to the log.
std::shared_ptr<const vehicle::WheelRailSetup> makeWheelRail(const vehicle::WheelRailSpec& spec);

/// Builds the vehicle–track model of an already read case (standalone, modal, tests).
std::unique_ptr<vehicle::TrainDynamicsModel> makeTrainModel(const config::DynamicsCase& dc);

/// Builds the model of a case for the DDS dynamics role (validates the case; throws
/// railcosim::config::ConfigError on bad input).
std::unique_ptr<core::DynamicsModel> makeDynamicsModel(const railcosim::config::CaseDocument& doc);

}  // namespace railcosim::dynamics::app
