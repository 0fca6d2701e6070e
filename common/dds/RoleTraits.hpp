#pragma once

#include "Railcosim.h"
#include "common/core/CoupledModel.hpp"
#include "common/dds/TopicNames.hpp"

namespace railcosim::dds {

/// Topics and role of a model type.
template <class Model>
struct RoleTraits;

template <>
struct RoleTraits<core::FluidModel> {
  using InMsg = msg::BodyKinematics;
  using OutMsg = msg::AeroLoads;
  static constexpr const char* kInTopic = topic::kKinematicsApplied;
  static constexpr const char* kOutTopic = topic::kLoadsComputed;
  static constexpr msg::NodeRole kRole = msg::ROLE_FLUID;
};

template <>
struct RoleTraits<core::DynamicsModel> {
  using InMsg = msg::AeroLoads;
  using OutMsg = msg::BodyKinematics;
  static constexpr const char* kInTopic = topic::kLoadsApplied;
  static constexpr const char* kOutTopic = topic::kKinematicsSolved;
  static constexpr msg::NodeRole kRole = msg::ROLE_DYNAMICS;
};

}  // namespace railcosim::dds
