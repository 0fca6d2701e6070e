// Tunnel pressure waves of a train entering a tunnel: initial compression wave against Hara
// (1961) and Howe et al. (2000), and arrival times of the wave fronts at a point on the head car
// against the characteristic speeds (paper Fig. 12; references.md "Tunnel aerodynamics").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fluid_node/core/TunnelFlowSolver.hpp"

namespace railcosim::fluid::core {
namespace {

TrainSpec streamlinedTrain(double speed, double x0) {
  TrainSpec t;
  t.speed_m_s = speed;
  t.nose_start_x_m = x0;
  t.area_m2 = 11.2;  // β = 11.2 / 70 = 0.16 (references.md)
  t.perimeter_m = 12.0;
  t.nose_length_m = 7.0;
  t.tail_length_m = 7.0;
  t.cars = {{"head", 25.675}, {"middle", 24.775}, {"tail", 25.675}};
  return t;
}

struct Series {
  std::vector<double> t, p;
};

/// Runs the solver and records the gauge pressure at a tunnel point or at a point fixed to the
/// train (sBehindNose ≥ 0).
Series record(TunnelFlowSolver& solver, double tEnd, double dt, double xTunnel,
              double sBehindNose = -1.0) {
  Series s;
  for (double t = dt; t <= tEnd + 1e-12; t += dt) {
    solver.advanceTo(t);
    const double x = sBehindNose >= 0.0 ? solver.noseX_m() - sBehindNose : xTunnel;
    s.t.push_back(t);
    s.p.push_back(solver.gaugePressureAt(x));
  }
  return s;
}

/// Time of the steepest pressure rise (sign +1) or drop (sign −1) within [t0, t1].
double steepestFront(const Series& s, double t0, double t1, double sign) {
  double best = 0.0;
  double when = -1.0;
  for (std::size_t k = 1; k < s.t.size(); ++k) {
    const double tm = 0.5 * (s.t[k] + s.t[k - 1]);
    if (tm < t0 || tm > t1) continue;
    const double slope = sign * (s.p[k] - s.p[k - 1]);
    if (slope > best) {
      best = slope;
      when = tm;
    }
  }
  return when;
}

/// Mean pressure of the samples strictly inside (t0, t1).
double meanOver(const Series& s, double t0, double t1) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    if (s.t[k] > t0 && s.t[k] < t1) {
      sum += s.p[k];
      ++count;
    }
  }
  return sum / count;
}

// Initial compression wave of a streamlined train, β ≈ 0.16, U = 100 m/s. The theories assume
// inviscid flow and a loss-free nose, so the test switches wall friction, skin friction and the
// nose loss off (their effect is the pressure growth behind the front, checked separately).
// Hara (1961, in Baker et al., Train Aerodynamics, 2019): Δp = ½ρU²(1−(1−β)²)/((1−M)(M+(1−β)²));
// Howe et al. (2000, JFM 425): Δp ≈ ρU²β(1+β)/(1−M²). references.md: 2.56 kPa and 2.49 kPa.
TEST(TunnelWaveTest, InitialCompressionWaveMatchesHaraAndHowe) {
  FlowSolverSettings s;
  s.length_m = 600.0;
  s.cell_size_m = 1.0;
  s.train = streamlinedTrain(100.0, -20.0);
  s.train->skin_friction_coefficient = 0.0;
  TunnelFlowSolver solver(s);
  // Probe 100 m inside: the front passes at ≈ 0.2 + 100/345 s; the nose arrives at 1.2 s.
  const Series p = record(solver, 1.0, 0.002, 100.0);
  const double plateau = meanOver(p, 0.75, 0.95);
  const double rho = s.atmosphere.density();
  const double c = s.atmosphere.soundSpeed();
  const double u = 100.0;
  const double m = u / c;
  const double beta = 11.2 / 70.0;
  const double b2 = (1 - beta) * (1 - beta);
  const double hara = 0.5 * rho * u * u * (1 - b2) / ((1 - m) * (m + b2));
  const double howe = rho * u * u * beta * (1 + beta) / (1 - m * m);
  std::printf("compression wave: model %.1f Pa, Hara %.1f Pa, Howe %.1f Pa\n", plateau, hara, howe);
  EXPECT_NEAR(plateau, hara, 0.05 * hara);
  EXPECT_NEAR(plateau, howe, 0.05 * howe);

  // With tunnel and train friction the pressure keeps rising behind the front (Vardy 1996):
  // the friction of the growing length of train inside adds to the piston effect.
  FlowSolverSettings f = s;
  f.darcy_friction = 0.017;
  f.train->skin_friction_coefficient = 0.003;
  TunnelFlowSolver withFriction(f);
  const Series pf = record(withFriction, 1.0, 0.002, 100.0);
  EXPECT_GT(pf.p.back(), plateau + 50.0);
}

// Arrival of the wave fronts at a point on the head car (10 m behind the nose, cf. the paper's
// point hb, Fig. 12) in the paper's geometry (480 m, 70 m², 100 m/s), all losses and friction on.
// Predicted here from characteristic speeds (linear acoustics about the states of the
// quasi-steady train-entry theory):
//  ① the expansion wave of the tail entering travels forward along the annulus at c_a + u_a;
//  ② the compression front travels at c0 + (γ+1)/4·u1 (half-amplitude point of a weak wave),
//     reflects at the exit as an expansion (open-end delay 2δ/c of the radiation model) and
//     returns at c1 − u1 through the compressed air ahead of the train.
// Fronts are generated when the half-area point of the nose/tail passes the portal.
TEST(TunnelWaveTest, ReflectedWaveArrivalsMatchCharacteristicSpeeds) {
  FlowSolverSettings s;
  s.length_m = 480.0;
  s.cell_size_m = 1.0;
  s.darcy_friction = 0.017;
  s.train = streamlinedTrain(100.0, -100.0);
  s.train->nose_loss_coefficient = 0.05;
  s.train->tail_loss_coefficient = 0.1;
  s.train->skin_friction_coefficient = 0.003;
  TunnelFlowSolver solver(s);
  const double probeS = 10.0;
  const Series p = record(solver, 4.0, 0.001, 0.0, probeS);

  const TrainSpec& tr = *s.train;
  const double g = s.atmosphere.gamma;
  const double rho = s.atmosphere.density();
  const double c0 = s.atmosphere.soundSpeed();
  const double p0 = s.atmosphere.pressure_pa;
  const double u = tr.speed_m_s;
  const double m = u / c0;
  const double beta = tr.area_m2 / s.duct_area_m2;
  const double b2 = (1 - beta) * (1 - beta);
  const double dp1 = 0.5 * rho * u * u * (1 - b2) / ((1 - m) * (m + b2));  // Hara
  const double u1 = dp1 / (rho * c0);
  const double c1 = c0 + 0.5 * (g - 1) * u1;
  // Annulus flow (train frame, continuity and Bernoulli from the region ahead of the nose).
  const double w = (u1 - u) / (1 - beta);
  const double ua = u + w;
  const double pa = dp1 + 0.5 * rho * ((u1 - u) * (u1 - u) - w * w);
  const double ca = c0 * (1 + (g - 1) / (2 * g) * pa / p0);
  const double delta =
      s.portal.end_correction_factor * std::sqrt(s.duct_area_m2 / 3.14159265358979);

  const double tNose = (0.5 * tr.nose_length_m - tr.nose_start_x_m) / u;
  const double tTail = (tr.length_m() - 0.5 * tr.tail_length_m - tr.nose_start_x_m) / u;
  // ①
  const double t1 = tTail + (tr.length_m() - 0.5 * tr.tail_length_m - probeS) / (ca + ua - u);
  // ②
  const double tExit = tNose + s.length_m / (c0 + 0.25 * (g + 1) * u1) + 2 * delta / c0;
  const double back = c1 - u1;
  const double tMeetNose = (s.length_m + back * tExit - tr.nose_start_x_m) / (u + back);
  const double t2 = tMeetNose + probeS / (ca - ua + u);

  const double m1 = steepestFront(p, 0.85 * t1, 1.15 * t1, -1.0);
  const double m2 = steepestFront(p, 0.85 * t2, 1.15 * t2, -1.0);
  std::printf("wave (1) tail-entry expansion: model %.3f s, characteristics %.3f s\n", m1, t1);
  std::printf("wave (2) exit-reflected expansion: model %.3f s, characteristics %.3f s\n", m2, t2);
  EXPECT_NEAR(m1, t1, 0.02 * t1);
  EXPECT_NEAR(m2, t2, 0.02 * t2);
}

}  // namespace
}  // namespace railcosim::fluid::core

namespace railcosim::fluid::core {
namespace {

// A blunt nose (2 m, β = 0.36: the Patchway Mk I geometry of docs/fluid.md §7) entering a tunnel
// with a radiating portal, inviscid and loss-free as Hara (1961), U = 34.7 m/s. The portal's
// radiation is driven by the net volume flux through its plane (annulus outflow minus the
// entering train's volume): the entry wave converges to Hara's plateau and its overshoot vanishes
// with the grid (measured: peak/plateau/Hara 1505/1251/960 Pa at 1 m cells, where the nose spans
// two cells; 1074/1043 at 0.5 m, 978/978 at 0.25 m, 966/966 at 0.125 m: a 2 m nose needs
// ≤ 0.25 m cells for 2 %). Driving it by the annulus velocity alone left a spike that did not
// vanish (+20 to +24 % over the plateau at 2 to 0.25 m cells in the Mk I validation case: the
// end-correction mass accelerated by an outflow that the train's own volume cancels).
TEST(TunnelWaveTest, BluntNoseEntryWaveHasNoRadiationOvershoot) {
  double previousError = 1e300;
  for (double cell : {0.5, 0.25, 0.125}) {
    FlowSolverSettings s;
    s.length_m = 600.0;
    s.cell_size_m = cell;
    s.duct_area_m2 = 22.61;
    s.duct_perimeter_m = 18.19;
    TrainSpec t;
    t.speed_m_s = 34.7;
    t.nose_start_x_m = 0.0;
    t.area_m2 = 8.2;
    t.perimeter_m = 9.83;
    t.nose_length_m = 2.0;
    t.tail_length_m = 1.0;
    t.skin_friction_coefficient = 0.0;
    t.cars = {{"loco", 20.3}, {"coach", 80.0}};
    s.train = t;
    TunnelFlowSolver solver(s);
    const Series p = record(solver, 0.9, 0.002, 100.0);  // front passes 100 m at ≈ 0.29 s
    double plateau = 0.0, peak = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < p.t.size(); ++k) {
      if (p.t[k] < 0.7) peak = std::max(peak, p.p[k]);
      if (p.t[k] > 0.6 && p.t[k] < 0.8) {
        plateau += p.p[k];
        ++count;
      }
    }
    plateau /= count;
    const Atmosphere atm;
    const double rho = atm.density(), m = 34.7 / atm.soundSpeed(), beta = 8.2 / 22.61;
    const double b = (1.0 - beta) * (1.0 - beta);
    const double hara = 0.5 * rho * 34.7 * 34.7 * (1.0 - b) / ((1.0 - m) * (m + b));
    std::printf("blunt nose, %.3g m cells: peak %.0f Pa, plateau %.0f Pa, Hara %.0f Pa\n", cell,
                peak, plateau, hara);
    const double error = std::fabs(plateau - hara);
    EXPECT_LT(error, 0.5 * previousError) << cell;  // converges (observed order ≈ 1.8)
    previousError = error;
    if (cell <= 0.25) {
      EXPECT_LT(peak, 1.01 * plateau) << cell;
      EXPECT_NEAR(plateau, hara, 0.03 * hara) << cell;
    }
  }
}

}  // namespace
}  // namespace railcosim::fluid::core

namespace railcosim::fluid::core {
namespace {

/// Howe's compression-wave shape (Howe 1998, Proc. R. Soc. Lond. A 454; Howe et al. 2000, J.
/// Fluid Mech. 425, monopole term): p(t) ∝ ∫ a'(σ − y) ∂φ*/∂y dy, σ = U·t the nose's advance,
/// with the unflanged portal's ∂φ*/∂y = ½(1 + y/√(y² + R²)) (origin at the portal's image point)
/// and a smoothstep nose a = A_tr·σ₃(s/L_n). Returns the 10–90 % rise distance of that shape and
/// its largest slope per unit height [1/m] (computed here by quadrature, untruncated kernel).
struct HoweShape {
  double rise_m = 0.0;
  double max_slope_per_m = 0.0;
};

HoweShape howeShape(double noseLength, double radius) {
  auto shape = [&](double sigma, bool slope) {
    constexpr int kN = 4000;
    double sum = 0.0;
    for (int k = 0; k < kN; ++k) {
      const double u = (k + 0.5) * noseLength / kN;
      const double eta = u / noseLength;
      const double z = sigma - u;
      const double kernel = slope ? 0.5 * radius * radius / std::pow(z * z + radius * radius, 1.5)
                                  : 0.5 * (1.0 + z / std::sqrt(z * z + radius * radius));
      sum += 6.0 * eta * (1.0 - eta) * kernel / kN;
    }
    return sum;
  };
  auto crossing = [&](double level) {
    double lo = -100.0 * radius, hi = noseLength + 100.0 * radius;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (shape(mid, false) < level ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  HoweShape h;
  h.rise_m = crossing(0.9) - crossing(0.1);
  for (double sigma = -2.0 * radius; sigma <= noseLength + 2.0 * radius; sigma += 0.01)
    h.max_slope_per_m = std::max(h.max_slope_per_m, shape(sigma, true));
  return h;
}

struct FrontShape {
  double plateau_pa = 0.0;
  double rise_s = 0.0;
  double max_slope_pa_s = 0.0;
};

/// Plateau (mean over [t0, t1]), 10–90 % rise time and steepest slope of the first front.
FrontShape frontShape(const Series& p, double t0, double t1) {
  FrontShape f;
  f.plateau_pa = meanOver(p, t0, t1);
  auto firstAbove = [&](double level) {
    for (std::size_t k = 1; k < p.t.size(); ++k) {
      if (p.p[k] >= level) {
        const double w = (level - p.p[k - 1]) / (p.p[k] - p.p[k - 1]);
        return p.t[k - 1] + w * (p.t[k] - p.t[k - 1]);
      }
    }
    return p.t.back();
  };
  f.rise_s = firstAbove(0.9 * f.plateau_pa) - firstAbove(0.1 * f.plateau_pa);
  for (std::size_t k = 1; k < p.t.size() && p.t[k] < t0; ++k)
    f.max_slope_pa_s = std::max(f.max_slope_pa_s, (p.p[k] - p.p[k - 1]) / (p.t[k] - p.t[k - 1]));
  return f;
}

// The entry wave of a streamlined train (β = 0.16, 7 m nose, 70 m², U = 100 m/s; inviscid,
// loss-free as in Hara's and Howe's theories) with the 3D portal entry (PortalEntryGeometry)
// against Howe's linear theory of its shape: rise time (σ₉₀ − σ₁₀)/U and steepest gradient
// Δp·U·max(a_e')/A_tr of p ∝ ∫ a'(σ − y) ∂φ*/∂y dy with the unflanged portal's φ* (references in
// howeShape). Without the entry model the front rises over the nose alone, (7 m)/U. The plateau
// is the model's own, which is Hara's (InitialCompressionWaveMatchesHaraAndHowe), and must not
// change with the entry model: the smearing moves no volume, it only spreads its arrival.
TEST(TunnelWaveTest, EntryWaveRiseMatchesHowesIntegralWithItsKernel) {
  FlowSolverSettings s;
  s.cell_size_m = 0.5;
  s.length_m = 1000.0;
  s.train = streamlinedTrain(100.0, -30.0);
  s.train->skin_friction_coefficient = 0.0;
  s.train->cars = {{"head", 100.0}, {"middle", 100.0}, {"tail", 100.0}};  // tail enters at 3.3 s
  const double x = 150.0;  // the nose arrives at 1.8 s
  FrontShape shape[2];
  for (int k = 0; k < 2; ++k) {
    FlowSolverSettings c = s;
    c.portal_entry = k == 0 ? PortalEntryModel::None : PortalEntryModel::Howe;
    TunnelFlowSolver solver(c);
    const Series p = record(solver, 1.6, 0.0005, x);
    // Front passes 150 m at ≈ 0.3 + 150/340 s; plateau after it, before the nose comes near.
    shape[k] = frontShape(p, 1.3, 1.5);
  }
  const double radius = std::sqrt(s.duct_area_m2 / 3.14159265358979);
  const HoweShape howe = howeShape(s.train->nose_length_m, radius);
  const double u = s.train->speed_m_s;
  const double riseHowe = howe.rise_m / u;
  const double slopeHowe = shape[1].plateau_pa * u * howe.max_slope_per_m;
  std::printf(
      "entry front at %.0f m: plateau %.1f / %.1f Pa (none / howe); rise %.4f / %.4f s "
      "(Howe %.4f s, nose alone %.4f s); max dp/dt %.0f / %.0f Pa/s (Howe %.0f Pa/s)\n",
      x, shape[0].plateau_pa, shape[1].plateau_pa, shape[0].rise_s, shape[1].rise_s, riseHowe,
      0.5 * s.train->nose_length_m / u, shape[0].max_slope_pa_s, shape[1].max_slope_pa_s,
      slopeHowe);
  EXPECT_NEAR(shape[1].plateau_pa, shape[0].plateau_pa, 0.01 * shape[0].plateau_pa);
  EXPECT_NEAR(shape[1].rise_s, riseHowe, 0.10 * riseHowe);
  EXPECT_NEAR(shape[1].max_slope_pa_s, slopeHowe, 0.10 * slopeHowe);
  EXPECT_LT(shape[0].rise_s, 0.6 * riseHowe);  // the 1D entry: too steep by Howe's measure
}

}  // namespace
}  // namespace railcosim::fluid::core
