#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "common/core/BodyMotion.hpp"

namespace railcosim::core {

/// Kinematics of every body, index 0 = head car.
using KinematicsSet = std::vector<BodyMotion>;
/// Loads on every body, index 0 = head car.
using LoadSet = std::vector<BodyLoad>;

/// Number of scalars per body in the flattened coupling vectors.
inline constexpr std::size_t kKinematicsPerBody = 18;  // pos, vel, acc
inline constexpr std::size_t kLoadsPerBody = 6;        // force, moment

/// Flattens kinematics into [pos(6) vel(6) acc(6)] per body.
Eigen::VectorXd flatten(const KinematicsSet& set);
/// Flattens loads into [force(3) moment(3)] per body.
Eigen::VectorXd flatten(const LoadSet& set);
/// Inverse of flatten(KinematicsSet); size must be a multiple of kKinematicsPerBody.
KinematicsSet toKinematics(const Eigen::VectorXd& v);
/// Inverse of flatten(LoadSet); size must be a multiple of kLoadsPerBody.
LoadSet toLoads(const Eigen::VectorXd& v);

/// True when every value in the set is finite.
bool allFinite(const KinematicsSet& set);
bool allFinite(const LoadSet& set);

}  // namespace railcosim::core
