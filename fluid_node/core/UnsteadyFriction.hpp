#pragma once

#include <cstddef>
#include <vector>

namespace railcosim::fluid::core {

/// Frequency-dependent (unsteady) wall shear of turbulent duct flow after Zielke (1968) with the
/// turbulent weighting function of Vardy & Brown (2003, J. Sound Vib. 259(5), smooth walls):
///
///   τ_u(t) = (4μ/D) ∫₀ᵗ W(t − s) ∂u/∂s ds,   W = A* e^(−t'/C*) / √t',   t' = 4νt/D²,
///   A* = 1/(2√π),  C* = 12.86 / Re^κ,  κ = log10(15.29 / Re^0.0567),
///
/// added to the quasi-steady shear (λ/8)ρu|u|. τ_u is positive along u̇: an accelerating flow
/// feels more drag than the quasi-steady law gives (the wall layer lags the core flow), and the
/// high frequencies of a wave front are damped and dispersed more than the low ones. 1/√t' is
/// written as a sum of exponentials (trapezoidal rule in ln x of (1/√π)∫ x^(−½) e^(−x t') dx, two
/// nodes per decade and one node for the slow tail: relative error < 1.5e-3 for 0.1 ms … 40 s and
/// < 3e-3 up to 800 s with 20 nodes), so the convolution becomes K
/// recursive states per cell, each z_k(t + h) = e^(−b_k h) z_k + Δu (1 − e^(−b_k h))/(b_k h),
/// exact for u linear over the step (Trikha 1975, Vitkovsky et al. 2004 idea).
class UnsteadyFriction {
 public:
  /// D hydraulic diameter [m], ν kinematic viscosity [m²/s], Re the Reynolds number of the
  /// base flow that sets C* (the decay of W is slow at tunnel Re, so its value matters little).
  UnsteadyFriction(double hydraulicDiameter_m, double kinematicViscosity_m2_s, double reynolds);

  std::size_t termCount() const { return rate_.size(); }
  /// The Vardy–Brown weighting W at time t [s] after a unit velocity step (dimensionless).
  double weight(double t_s) const;
  /// Its sum-of-exponentials form used by the solver.
  double weightApprox(double t_s) const;
  /// τ_u [Pa] from the states z[0..K) of one cell, μ the dynamic viscosity [Pa s].
  double shearStress(const double* z, double dynamicViscosity_pa_s) const;

  /// Per-step factors for a step of h [s] (call once per step, then update every cell).
  void prepare(double h_s);
  /// z ← state after a step of h with the velocity change du [m/s] (linear in time).
  void update(double* z, double du_m_s) const;
  /// Many cells at once, node-major layout z[k·n + i] (vectorises over the cells): updates
  /// every cell with du[i] and writes τ_u of the new states to tau[i] [Pa].
  void updateCells(double* z, const double* du_m_s, double* tau_pa, std::size_t n,
                   double dynamicViscosity_pa_s) const;
  /// τ_u of cell i of n in the node-major layout [Pa].
  double shearStressOfCell(const double* z, std::size_t i, std::size_t n,
                           double dynamicViscosity_pa_s) const;

  double timeScale_s() const { return timeScale_s_; }  ///< D²/(4ν): t' = t / timeScale
  double cStar() const { return cStar_; }

 private:
  double diameter_m_;
  double timeScale_s_;
  double cStar_;
  double aStar_;
  std::vector<double> weight_;  // c_k: W ≈ Σ c_k e^(−b_k t)
  std::vector<double> rate_;    // b_k [1/s]
  std::vector<double> decay_, gain_;
};

}  // namespace railcosim::fluid::core
