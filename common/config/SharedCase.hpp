#pragma once

#include <optional>
#include <string>
#include <vector>

namespace railcosim::config {

/// `run` (CaseSchema).
struct RunSection {
  double t_end_s = 0.0;
  double dt_s = 0.0;
  unsigned long steps = 0;  ///< t_end_s / dt_s, a whole number
  double progressInterval_s = 2.0;
  double startupTimeout_s = 60.0;
  double sampleTimeout_s = 300.0;
  double peerTimeout_s = 2.5;
};

/// One entry of `train.cars`.
struct CarSection {
  std::string name;
  std::optional<double> length_m;
};

/// `train`. Keys without a plain default are nullopt when absent; the nodes that need them say
/// so (SharedCase::require).
struct TrainSection {
  std::optional<double> speed_m_s;
  double noseStartX_m = 0.0;
  std::optional<double> area_m2;
  std::optional<double> perimeter_m;
  std::optional<double> noseLength_m;
  std::optional<double> tailLength_m;
  std::optional<double> noseLossCoefficient;
  std::optional<double> tailLossCoefficient;
  std::optional<double> skinFrictionCoefficient;
  std::vector<CarSection> cars;
  std::vector<std::string> bodyNames() const;
  double length_m() const;  ///< sum of the car lengths given (0 if none)
};

/// `tunnel.portal`.
struct PortalSection {
  double entryLossCoefficient = 0.5;
  double endCorrectionFactor = 0.61;
  bool radiation = true;
};

/// `tunnel`.
struct TunnelSection {
  double length_m = 0.0;
  double area_m2 = 0.0;
  double perimeter_m = 0.0;
  double roughness_m = 0.0;
  PortalSection portal;
};

/// A relative and absolute tolerance of one coupled quantity.
struct ToleranceSection {
  double relative = 1e-6;
  double absolute = 0.0;
};

/// `coupling`; enumerations as their schema names ("implicit", "iqn_ils", ...).
struct CouplingSection {
  std::string mode;
  std::string scheme = "serial";
  std::string acceleration = "iqn_ils";
  double relaxation = 0.5;
  int iqnMaxColumns = 50;
  int iqnReuseSteps = 8;
  double iqnFilterEpsilon = 1e-10;
  ToleranceSection kinematics;
  ToleranceSection loads;
  int minIterations = 1;
  int maxIterations = 50;
  bool acceptOnLoads = false;
  std::string predictor = "linear";
  double divergenceGrowthFactor = 1e4;
  int divergenceGrowthIterations = 5;
  unsigned long checkpointEverySteps = 0;  ///< coupling.checkpoint (interval_s in steps); 0 = off
  int checkpointKeep = 2;
};

/// `launch`.
struct LaunchSection {
  std::string fluid;
  std::string dynamics;
};

/// The validated shared sections of a case, read the same way by every node (SharedCaseReader).
struct SharedCase {
  std::string source;  ///< case name in messages
  RunSection run;
  TrainSection train;
  std::optional<TunnelSection> tunnel;
  std::optional<CouplingSection> coupling;
  LaunchSection launch;
};

}  // namespace railcosim::config
