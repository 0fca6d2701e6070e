#include "coupler_node/config/CouplerConfigReader.hpp"

#include "common/config/SharedCaseReader.hpp"

namespace railcosim::coupler::config {

core::CouplerSettings readCouplerSettings(const railcosim::config::CaseDocument& document) {
  const railcosim::config::SharedCase shared = railcosim::config::SharedCaseReader::read(document);
  core::CouplerSettings s;
  s.caseName = document.sourceName();
  s.t_end_s = shared.run.t_end_s;
  s.dt_s = shared.run.dt_s;
  s.progressInterval_s = shared.run.progressInterval_s;
  s.timeouts.startup_s = shared.run.startupTimeout_s;
  s.timeouts.sample_s = shared.run.sampleTimeout_s;
  s.timeouts.peer_s = shared.run.peerTimeout_s;

  if (!shared.coupling) {
    document.root().fail("coupling",
                         "missing required key 'coupling' (coupler_node needs it: the section "
                         "says how fluid and dynamics are coupled, at least coupling.mode)");
  }
  const railcosim::config::CouplingSection& c = *shared.coupling;
  s.mode = c.mode == "none"       ? core::CouplingMode::None
           : c.mode == "one_way"  ? core::CouplingMode::OneWay
           : c.mode == "explicit" ? core::CouplingMode::Explicit
                                  : core::CouplingMode::Implicit;
  s.scheme = c.scheme == "serial" ? core::SchemeKind::Serial : core::SchemeKind::Parallel;
  s.acceleration.kind = c.acceleration == "constant" ? core::AccelerationKind::Constant
                        : c.acceleration == "aitken" ? core::AccelerationKind::Aitken
                                                     : core::AccelerationKind::IqnIls;
  s.acceleration.relaxation = c.relaxation;
  s.acceleration.maxColumns = c.iqnMaxColumns;
  s.acceleration.reuseSteps = c.iqnReuseSteps;
  s.acceleration.filterEpsilon = c.iqnFilterEpsilon;
  s.convergence.maxIterations = c.maxIterations;
  s.convergence.minIterations = c.minIterations;
  const bool serialImplicit =
      s.mode == core::CouplingMode::Implicit && s.scheme == core::SchemeKind::Serial;
  s.convergence.acceptOnLoads = c.acceptOnLoads && serialImplicit;
  if (c.acceptOnLoads && !serialImplicit) {
    s.notes.push_back(
        "coupling.accept_on_loads: applies to implicit serial coupling only; not "
        "used with mode " +
        c.mode + ", scheme " + c.scheme);
  }
  s.convergence.kinematics.relative = c.kinematics.relative;
  s.convergence.kinematics.absolute = c.kinematics.absolute;
  s.convergence.loads.relative = c.loads.relative;
  s.convergence.loads.absolute = c.loads.absolute;
  s.predictor = c.predictor == "constant" ? core::PredictorKind::Constant
                : c.predictor == "linear" ? core::PredictorKind::Linear
                                          : core::PredictorKind::Quadratic;
  s.divergence.growthFactor = c.divergenceGrowthFactor;
  s.divergence.growthIterations = c.divergenceGrowthIterations;
  s.checkpoint.everySteps = c.checkpointEverySteps;
  s.checkpoint.keep = c.checkpointKeep;

  s.fluidCommand = shared.launch.fluid;
  s.dynamicsCommand = shared.launch.dynamics;
  s.bodies = shared.train.bodyNames();
  return s;
}

}  // namespace railcosim::coupler::config
