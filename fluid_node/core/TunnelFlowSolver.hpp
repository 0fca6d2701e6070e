#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "fluid_node/core/Airshaft.hpp"
#include "fluid_node/core/EulerFlux.hpp"
#include "fluid_node/core/FluidSpec.hpp"
#include "fluid_node/core/PortalBoundary.hpp"
#include "fluid_node/core/PortalEntryGeometry.hpp"
#include "fluid_node/core/TrainGeometry.hpp"
#include "fluid_node/core/UnsteadyFriction.hpp"

namespace railcosim::fluid::core {

/// What bounds the duct at each end.
enum class BoundaryKind {
  Portal,        ///< open tunnel end into still air (PortalBoundary)
  Wall,          ///< closed end (reflecting)
  Transmissive,  ///< zero-gradient extrapolation (test problems)
  Periodic,      ///< left and right ends joined (test problems; no train)
};

struct FlowSolverSettings {
  double length_m = 480.0;   ///< duct from x = 0 to x = length_m
  double cell_size_m = 1.0;  ///< target; the solver uses length / round(length / size)
  double duct_area_m2 = 70.0;
  double duct_perimeter_m = 30.5;
  double darcy_friction = 0.0;  ///< tunnel wall λ, τ = (λ/8)ρu|u|
  /// Unsteady tunnel-wall shear on top of the quasi-steady one; Re of its weighting (> 2000).
  UnsteadyFrictionModel unsteady_friction = UnsteadyFrictionModel::None;
  double unsteady_friction_reynolds = 1e6;
  BoundaryKind left = BoundaryKind::Portal;
  BoundaryKind right = BoundaryKind::Portal;
  PortalSpec portal;
  /// Howe: while the nose or tail is near a portal its area law is smeared with the portal's
  /// potential (PortalEntryGeometry); None: the train's own area law everywhere.
  PortalEntryModel portal_entry = PortalEntryModel::None;
  std::vector<AirshaftSpec> airshafts;  ///< side branches to the open air (Airshaft)
  Atmosphere atmosphere;                ///< gas, outside state and initial state
  NumericsSpec numerics;
  std::optional<TrainSpec> train;  ///< moving area change; nullopt: empty duct
};

/// What the loads model needs from the flow along one car (the part inside the duct).
struct CarFlowSample {
  double inside_fraction = 0.0;     ///< of the car length inside [0, L]
  double pressure_force_x_n = 0.0;  ///< from the gauge pressure on the car's area changes/ends
  double friction_force_x_n = 0.0;  ///< skin friction + nose/tail loss reaction on the car
  double relative_speed_m_s = 0.0;  ///< mean U − u over the inside part
  double density_kg_m3 = 0.0;       ///< mean over the inside part
};

/// Quasi-1D unsteady compressible flow in a duct with a moving train (design §5; docs/fluid.md).
///
/// Conserved per unit length: Q = Ā (ρ, ρu, E), with Ā(x,t) = A_duct − A_train(x_nose(t) − x):
///   ∂Q/∂t + ∂(A F)/∂x = (0, p ∂A/∂x + f, −p ∂A/∂t + f_train U).
/// Finite volumes, MUSCL on (ρ, u, p) with a TVD limiter, HLLC fluxes, SSP-RK2/3 sub-steps
/// limited by CFL. The area source is discretised as p_i (A_{i+½} − A_{i−½}) and combined with
/// the pressure flux, so a uniform state at rest stays at rest (well balanced). Cell areas and
/// their rates are exact integrals of the train's area law. f: wall friction of the tunnel and
/// of the train (relative velocity), nose/tail losses; the train's forces do work f·U.
class TunnelFlowSolver {
 public:
  /// The whole evolving state: copy it to checkpoint, setState to restore.
  struct State {
    std::vector<double> mass;      ///< Ā ρ [kg/m]
    std::vector<double> momentum;  ///< Ā ρ u [kg/s]
    std::vector<double> energy;    ///< Ā E [J/m]
    double phi_left_m_s = 0.0;     ///< portal radiation states (outward velocity, low-passed)
    double phi_right_m_s = 0.0;
    /// Unsteady-friction states, K per cell, node-major (node k of cell i at k·n + i); empty
    /// when off.
    std::vector<double> wall_memory;
    std::vector<double> wall_shear;          ///< τ_u of wall_memory per cell [Pa]; empty when off
    std::vector<double> shaft_velocity_m_s;  ///< per airshaft, positive out of the tunnel
    std::vector<AirshaftWaveHistory> shaft_waves;  ///< per airshaft
    double time_s = 0.0;
    std::uint64_t substeps = 0;
  };

  explicit TunnelFlowSolver(const FlowSolverSettings& settings, double start_time_s = 0.0);

  /// Replaces the flow by the given primitive states (one per cell) at the current time.
  void setPrimitives(const std::vector<Primitive>& cells);
  /// Advances to t_end_s with CFL-limited sub-steps.
  void advanceTo(double t_end_s);

  const State& state() const { return state_; }
  void setState(const State& s);
  double time_s() const { return state_.time_s; }

  std::size_t cellCount() const { return n_; }
  double cellSize_m() const { return dx_; }
  double cellCentre_m(std::size_t i) const { return (static_cast<double>(i) + 0.5) * dx_; }
  double length_m() const { return length_; }
  /// Nose-tip position at the state time [m] (train runs at constant speed).
  double noseX_m() const;
  double noseX_m(double t_s) const;

  /// Primitive state of cell i at the state time.
  Primitive primitive(std::size_t i) const;
  /// Mean flow area of cell i at the state time [m²].
  double cellArea_m2(std::size_t i) const;
  /// Gauge pressure p − p_atm at x (linear between cell centres; 0 outside the duct) [Pa].
  double gaugePressureAt(double x_m) const;
  /// Velocity at x (linear between cell centres; 0 outside the duct) [m/s].
  double velocityAt(double x_m) const;
  /// Flow along the car between sFront and sRear behind the nose tip.
  CarFlowSample sampleCar(double sFront_m, double sRear_m) const;

  double totalMass_kg() const;
  double totalEnergy_j() const;
  double darcyFriction() const { return settings_.darcy_friction; }
  const std::vector<Airshaft>& airshafts() const { return shafts_; }
  /// Gauge pressure in airshaft k, depth_m below its top, at the state time [Pa].
  double shaftGaugePressureAt(std::size_t k, double depth_m) const {
    return shafts_.at(k).gaugePressureAt(state_.shaft_waves.at(k), state_.time_s, depth_m);
  }
  /// Mass flux out through airshaft k at the state time [kg/s].
  double shaftMassFlow_kg_s(std::size_t k) const;

 private:
  struct Conserved {
    std::vector<double> m, p, e;
    double phiL = 0.0, phiR = 0.0;
  };

  void updateGeometry(double t);
  void computePrimitives(const std::vector<double>& m, const std::vector<double>& mom,
                         const std::vector<double>& e, double t);
  double maxSignalSpeed() const;
  void assembleRhs(const Conserved& q, double t, Conserved& rhs);
  // Steps of assembleRhs: limited slopes of the primitives, the end faces' fluxes, the cells'
  // flux balance with the train and wall forces.
  void computeSlopes();
  void leftEndFlux(double phiL);
  void rightEndFlux(double phiR);
  void cellResiduals(Conserved& rhs) const;
  void recordShaftWaves();
  void substep(double h);
  void beginUnsteadyFriction();
  void endUnsteadyFriction(double h);
  double cellAreaAt(std::size_t i, double noseX) const;
  /// Train volume in cell i as the air sees it (with the entry model's smearing) [m³].
  double trainVolumeInCell(std::size_t i, double noseX) const;
  /// Whether the entry model smears the nose or the tail with the nose tip at noseX.
  bool smeared(double noseX) const;
  /// Extent of the train's effect beyond its nose and tail [m] (the entry kernel's support).
  double trainReach_m(double noseX) const;
  Primitive toPrimitive(double m, double mom, double e, double area) const;
  /// Central-difference pressure gradient at cell i at the state time [Pa/m].
  double pressureSlope(std::size_t i, double noseX) const;
  Primitive reconstructedLeftOfFace(std::size_t face) const;
  Primitive reconstructedRightOfFace(std::size_t face) const;
  void trainForcesPerLength(std::size_t i, const Primitive& w, double* fTrain, double* fWall) const;

  FlowSolverSettings settings_;
  std::optional<TrainGeometry> geometry_;
  std::optional<PortalEntryGeometry> entry_;
  PortalBoundary portal_;
  std::optional<UnsteadyFriction> unsteady_;
  std::vector<Airshaft> shafts_;
  std::vector<double> uStart_;  // u at the start of the sub-step, then its change [m/s]
  std::size_t n_;
  double dx_;
  double length_;
  double gamma_;
  double pAtm_;
  double trainSpeed_;
  double trainX0_;
  double trainLength_;
  State state_;

  // Scratch of one stage (geometry at the stage time, primitives, slopes, face fluxes).
  std::vector<double> faceArea_, cellArea_, cellAreaRate_, trainPerimeter_, noseWeight_,
      tailWeight_;
  std::size_t trainLo_ = 0, trainHi_ = 0;  // cell range holding non-default geometry
  std::vector<double> rho_, u_, p_, dRho_, dU_, dP_;
  std::vector<Flux> flux_;
  double faceOutLeft_ = 0.0, faceOutRight_ = 0.0;  // net outward volume flux per tunnel area
  Conserved q0_, q1_, rhs_;
};

}  // namespace railcosim::fluid::core
