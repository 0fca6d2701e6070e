#pragma once

#include "common/core/BodySets.hpp"
#include "common/core/StepInfo.hpp"

namespace railcosim::coupler::core {

/// How the coupling scheme reaches the two solvers. The DDS implementation publishes on the
/// topics of docs/protocol.md; tests use an in-process one. receive* block until the answer
/// for (step.step, step.iteration) arrives and throw on timeout, node loss or a node error.
class CouplingTransport {
 public:
  virtual ~CouplingTransport() = default;
  virtual void beginStep(const railcosim::core::StepInfo& step) = 0;
  /// Applied kinematics for the fluid (values at step.endTime()).
  virtual void sendKinematics(const railcosim::core::StepInfo& step,
                              const railcosim::core::KinematicsSet& applied) = 0;
  /// Applied loads for the dynamics (values at step.endTime()).
  virtual void sendLoads(const railcosim::core::StepInfo& step,
                         const railcosim::core::LoadSet& applied) = 0;
  virtual railcosim::core::LoadSet receiveLoads(const railcosim::core::StepInfo& step) = 0;
  virtual railcosim::core::KinematicsSet receiveKinematics(
      const railcosim::core::StepInfo& step) = 0;
  virtual void acceptStep(const railcosim::core::StepInfo& step) = 0;
};

}  // namespace railcosim::coupler::core
