#pragma once

#include <memory>
#include <string>

#include "common/config/CaseDocument.hpp"
#include "dynamics_node/app/MakeDynamicsModel.hpp"
#include "dynamics_node/config/DynamicsCaseReader.hpp"
#include "dynamics_node/core/vehicle/WheelRailSetup.hpp"

namespace railcosim::dynamics::test {

/// The paper case (cases/paper/base.yaml) as read by the node.
inline config::DynamicsCase paperCase() {
  return config::readDynamicsCase(railcosim::config::CaseDocument::fromFile(
      std::string(RAILCOSIM_SOURCE_DIR) + "/cases/paper/dynamics_standalone.yaml"));
}

/// One contact table for all tests of a binary (building it takes about a second).
inline std::shared_ptr<const vehicle::WheelRailSetup> sharedWheelRail() {
  static const auto setup =
      std::make_shared<const vehicle::WheelRailSetup>(paperCase().train.wheelRail);
  return setup;
}

}  // namespace railcosim::dynamics::test
