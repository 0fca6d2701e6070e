#include "common/core/BodySets.hpp"

#include <stdexcept>

namespace railcosim::core {

Eigen::VectorXd flatten(const KinematicsSet& set) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(set.size() * kKinematicsPerBody));
  for (std::size_t b = 0; b < set.size(); ++b) {
    const auto o = static_cast<Eigen::Index>(b * kKinematicsPerBody);
    v.segment<6>(o) = set[b].pos;
    v.segment<6>(o + 6) = set[b].vel;
    v.segment<6>(o + 12) = set[b].acc;
  }
  return v;
}

Eigen::VectorXd flatten(const LoadSet& set) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(set.size() * kLoadsPerBody));
  for (std::size_t b = 0; b < set.size(); ++b) {
    const auto o = static_cast<Eigen::Index>(b * kLoadsPerBody);
    v.segment<3>(o) = set[b].force;
    v.segment<3>(o + 3) = set[b].moment;
  }
  return v;
}

KinematicsSet toKinematics(const Eigen::VectorXd& v) {
  if (v.size() % static_cast<Eigen::Index>(kKinematicsPerBody) != 0) {
    throw std::invalid_argument("toKinematics: vector size is not a multiple of 18");
  }
  KinematicsSet set(static_cast<std::size_t>(v.size()) / kKinematicsPerBody);
  for (std::size_t b = 0; b < set.size(); ++b) {
    const auto o = static_cast<Eigen::Index>(b * kKinematicsPerBody);
    set[b].pos = v.segment<6>(o);
    set[b].vel = v.segment<6>(o + 6);
    set[b].acc = v.segment<6>(o + 12);
  }
  return set;
}

LoadSet toLoads(const Eigen::VectorXd& v) {
  if (v.size() % static_cast<Eigen::Index>(kLoadsPerBody) != 0) {
    throw std::invalid_argument("toLoads: vector size is not a multiple of 6");
  }
  LoadSet set(static_cast<std::size_t>(v.size()) / kLoadsPerBody);
  for (std::size_t b = 0; b < set.size(); ++b) {
    const auto o = static_cast<Eigen::Index>(b * kLoadsPerBody);
    set[b].force = v.segment<3>(o);
    set[b].moment = v.segment<3>(o + 3);
  }
  return set;
}

bool allFinite(const KinematicsSet& set) {
  for (const auto& m : set) {
    if (!m.pos.allFinite() || !m.vel.allFinite() || !m.acc.allFinite()) return false;
  }
  return true;
}

bool allFinite(const LoadSet& set) {
  for (const auto& l : set) {
    if (!l.force.allFinite() || !l.moment.allFinite()) return false;
  }
  return true;
}

}  // namespace railcosim::core
