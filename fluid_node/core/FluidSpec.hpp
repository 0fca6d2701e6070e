#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace railcosim::fluid::core {

/// Which aerodynamic environment the fluid node models.
enum class EnvironmentKind {
  Tunnel1d,  ///< quasi-1D compressible flow in a single-track tunnel (design §5)
  OpenAir,   ///< no tunnel: still air, quasi-steady open-air coefficients only
};

/// Slope limiter of the MUSCL reconstruction.
enum class Limiter { Minmod, VanLeer, MonotonizedCentral };

/// Strong-stability-preserving Runge-Kutta scheme of the sub-steps.
enum class TimeIntegrator { SspRk2, SspRk3 };

/// Still ambient air (ideal gas). Defaults: ISA sea level.
struct Atmosphere {
  double pressure_pa = 101325.0;
  double temperature_k = 288.15;
  double gamma = 1.4;                  ///< ratio of specific heats [-]
  double gas_constant_j_kgk = 287.05;  ///< specific gas constant of air [J/(kg K)]

  double density() const { return pressure_pa / (gas_constant_j_kgk * temperature_k); }
  /// Dynamic viscosity of air, Sutherland's law (μ_ref 1.716e-5 Pa s at 273.15 K, S = 110.4 K;
  /// White, Viscous Fluid Flow): 1.789e-5 Pa s at 288.15 K [Pa s].
  double dynamicViscosity() const {
    return 1.458e-6 * std::pow(temperature_k, 1.5) / (temperature_k + 110.4);
  }
  double soundSpeed() const { return std::sqrt(gamma * gas_constant_j_kgk * temperature_k); }
};

struct CarSpec {
  std::string name;
  double length_m = 25.0;
};

/// The train: one sealed body of constant cross-section with a streamlined nose and tail,
/// cut into cars at the windshields for the loads. Runs at constant speed along +x.
struct TrainSpec {
  double speed_m_s = 100.0;
  double nose_start_x_m = -100.0;  ///< nose tip at t = 0 (entrance portal at x = 0)
  double area_m2 = 11.2;
  double perimeter_m = 12.0;
  double nose_length_m = 7.0;  ///< tip to full cross-section
  double tail_length_m = 7.0;
  double nose_loss_coefficient = 0.0;  ///< total-pressure loss ξ ½ρw|w| of the flow past the nose
  double tail_loss_coefficient = 0.0;
  double skin_friction_coefficient = 0.003;  ///< τ = ½ ρ c_f w|w|
  std::vector<CarSpec> cars;

  double length_m() const {
    double l = 0.0;
    for (const auto& c : cars) l += c.length_m;
    return l;
  }
  /// Distance of the front of car k behind the nose tip [m].
  double carFrontOffset_m(std::size_t k) const {
    double s = 0.0;
    for (std::size_t j = 0; j < k; ++j) s += cars[j].length_m;
    return s;
  }
};

struct TunnelSpec {
  double length_m = 480.0;
  double area_m2 = 70.0;
  double perimeter_m = 30.5;
  double roughness_m = 0.004;  ///< equivalent sand roughness of the wall

  double hydraulicDiameter_m() const { return 4.0 * area_m2 / perimeter_m; }
};

/// A ventilation shaft from the tunnel roof to the open air (Airshaft): a side branch whose air
/// column is accelerated by the tunnel pressure at its foot against its losses.
struct AirshaftSpec {
  double x_m = 0.0;            ///< centre of the opening along the tunnel (entrance portal x = 0)
  double area_m2 = 5.0;        ///< shaft cross-section
  double perimeter_m = 8.0;    ///< shaft wetted perimeter
  double length_m = 25.0;      ///< tunnel roof to the top opening
  double roughness_m = 0.003;  ///< shaft wall sand roughness (fully rough Darcy factor)
  /// Total-pressure loss ξ·½ρv² (v the shaft velocity) of the flow tunnel → air: junction
  /// entry plus the kinetic energy lost at the top.
  double loss_out = 1.5;
  /// Same for air → tunnel: top entry plus the jet's kinetic energy lost in the tunnel.
  double loss_in = 1.5;
  /// End corrections of both ends together, δ = factor · √(A_shaft/π), added to the inertia.
  double end_correction_factor = 1.64;
};

/// Open tunnel ends (both portals alike).
struct PortalSpec {
  double entry_loss_coefficient = 0.5;  ///< inflow loss ζ: p = p0 − (1+ζ)½ρu² (quasi-steady)
  /// End correction δ = factor · √(A/π); sets the radiation time constant τ = δ / c.
  double end_correction_factor = 0.61;
  bool radiation = true;  ///< false: pressure-release end p = p_atm at the portal plane
};

/// Frequency-dependent wall shear (UnsteadyFriction) of the tunnel wall.
enum class UnsteadyFrictionModel {
  None,       ///< quasi-steady (λ/8)ρu|u| only
  VardyBrown  ///< + Zielke convolution with the Vardy & Brown (2003) turbulent weighting
};

/// How the train's entry into (and exit from) a portal acts on the tunnel air.
enum class PortalEntryModel {
  None,  ///< the train's area law enters the 1D tunnel as it is (front rise = nose length / U)
  Howe   ///< near a portal, the area law smeared with the portal's φ* (PortalEntryGeometry)
};

struct WallFrictionSpec {
  UnsteadyFrictionModel unsteady = UnsteadyFrictionModel::VardyBrown;
  /// Re of the base flow that sets the decay of the weighting; 0: β·U·D_h/ν (the piston flow).
  double reynolds_number = 0.0;
};

struct NumericsSpec {
  double cell_size_m = 1.0;
  double cfl = 0.8;
  Limiter limiter = Limiter::VanLeer;
  TimeIntegrator integrator = TimeIntegrator::SspRk3;
};

/// Quasi-steady coefficients of one car (reference area = train.area_m2, speed = air speed
/// relative to the car). Lift z up, side force y left; see docs/fluid.md for the sources.
struct CarAeroCoefficients {
  double drag_open = 0.08;             ///< C_D in open air (used outside the tunnel)
  double lift_open = 0.0;              ///< C_L in open air
  double lift_tunnel = 0.0;            ///< C_L inside the tunnel
  double side_open = 0.0;              ///< mean C_Y in open air (straight track, no crosswind)
  double side_tunnel = 0.0;            ///< mean C_Y in the tunnel
  double lift_slope_per_rad = 0.0;     ///< dC_L/dα
  double side_slope_per_rad = 0.0;     ///< dC_Y/dβ
  double lift_per_heave_per_m = 0.0;   ///< dC_L/dz (ground clearance) [1/m]
  double side_per_offset_per_m = 0.0;  ///< dC_Y/dy inside the tunnel (wall proximity) [1/m]
  double pressure_centre_x_m = 0.0;    ///< centre of pressure ahead of the CG [m]
  double pressure_centre_z_m = 0.0;    ///< side-force centre above the CG [m]
  double drag_height_m = 0.0;          ///< drag line of action above the CG [m]
};

/// Optional random wake buffeting of the tail car (seeded, reproducible).
struct BuffetingSpec {
  bool enabled = false;
  std::uint64_t seed = 1;
  double lift_rms = 0.02;  ///< rms of the lift-coefficient fluctuation
  double side_rms = 0.02;  ///< rms of the side-force-coefficient fluctuation
  double strouhal = 0.2;   ///< corner frequency f = St · V / height
  double height_m = 3.7;   ///< car height used in the Strouhal number
};

struct LoadModelSpec {
  std::vector<CarAeroCoefficients> cars;     ///< one per train car
  double admittance_time_constant_s = 0.02;  ///< first-order lag of the lift/side forces
  BuffetingSpec buffeting;
};

struct TunnelProbeSpec {
  std::string name;
  double x_m = 0.0;
};

struct TrainProbeSpec {
  std::string name;
  std::size_t car = 0;
  double x_m = 0.0;  ///< behind the front of the car
  /// Adds cp·½ρw² to the static pressure (1 at a stagnation point such as the nose tip).
  double stagnation_cp = 0.0;
};

/// A pressure sensor on the wall of an airshaft, `depth_m` below its top opening.
struct ShaftProbeSpec {
  std::string name;
  std::size_t shaft = 0;  ///< index into FluidSpec::airshafts
  double depth_m = 0.0;
};

/// Everything the fluid model needs, validated by the config layer.
struct FluidSpec {
  EnvironmentKind environment = EnvironmentKind::Tunnel1d;
  Atmosphere atmosphere;
  TrainSpec train;
  TunnelSpec tunnel;
  PortalSpec portal;
  PortalEntryModel portal_entry = PortalEntryModel::Howe;
  WallFrictionSpec wall_friction;
  std::vector<AirshaftSpec> airshafts;  ///< ordered by x, openings not overlapping
  NumericsSpec numerics;
  LoadModelSpec loads;
  std::vector<TunnelProbeSpec> tunnel_probes;
  std::vector<TrainProbeSpec> train_probes;
  std::vector<ShaftProbeSpec> shaft_probes;
  double start_time_s = 0.0;
};

}  // namespace railcosim::fluid::core
