#include "dynamics_node/core/track/DiscreteSupportTrack.hpp"

#include <array>
#include <stdexcept>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

namespace railcosim::dynamics::track {
namespace {

using cd = std::complex<double>;
constexpr int kElementsPerBay = 4;

/// Hermite beam element matrices (w1, θ1, w2, θ2): bending stiffness and the consistent
/// "mass" matrix per unit line density (used for mass and for a Winkler foundation).
std::array<std::array<double, 4>, 4> bending(double ei, double l) {
  const double c = ei / (l * l * l);
  return {{{12 * c, 6 * l * c, -12 * c, 6 * l * c},
           {6 * l * c, 4 * l * l * c, -6 * l * c, 2 * l * l * c},
           {-12 * c, -6 * l * c, 12 * c, -6 * l * c},
           {6 * l * c, 2 * l * l * c, -6 * l * c, 4 * l * l * c}}};
}
std::array<std::array<double, 4>, 4> consistent(double density, double l) {
  const double c = density * l / 420.0;
  return {{{156 * c, 22 * l * c, 54 * c, -13 * l * c},
           {22 * l * c, 4 * l * l * c, 13 * l * c, -3 * l * l * c},
           {54 * c, 13 * l * c, 156 * c, -22 * l * c},
           {-13 * l * c, -3 * l * l * c, -22 * l * c, 4 * l * l * c}}};
}

}  // namespace

DiscreteSupportTrack::DiscreteSupportTrack(const SlabTrackParams& p, int baysEachSide)
    : p_(p), bays_(baysEachSide) {
  if (baysEachSide < 5) throw std::invalid_argument("track: at least 5 bays each side");
}

cd DiscreteSupportTrack::vertical(double w, LoadPoint at) const {
  return solve(w, at, true);
}
cd DiscreteSupportTrack::lateral(double w, LoadPoint at) const {
  return solve(w, at, false);
}

cd DiscreteSupportTrack::solve(double w, LoadPoint at, bool vert) const {
  const int elements = 2 * bays_ * kElementsPerBay;
  const int nodes = elements + 1;
  const double le = p_.fastenerSpacing_m / kElementsPerBay;
  // Node 0 .. nodes−1; the load node is the middle one. Fasteners every kElementsPerBay nodes,
  // offset by half a bay for a mid-span load.
  const int mid = nodes / 2;
  const int offset = at == LoadPoint::OverFastener ? 0 : kElementsPerBay / 2;
  const int railDofs = 2 * nodes;
  const int n = vert ? 2 * railDofs : railDofs;  // rail (w, θ) then slab (w, θ)
  std::vector<Eigen::Triplet<cd>> t;
  const double eiR = vert ? p_.railBendingVertical_Nm2() : p_.railBendingLateral_Nm2();
  const auto kr = bending(eiR, le);
  const auto mr = consistent(p_.railMass_kg_m, le);
  const auto ks = bending(p_.slabBending_Nm2(), le);
  const auto ms = consistent(p_.slabMass_kg_m, le);
  const cd support(p_.supportStiffness_N_m2, w * p_.supportDamping_Ns_m2);
  const auto fs = consistent(1.0, le);
  for (int e = 0; e < elements; ++e) {
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        const int gi = 2 * e + i, gj = 2 * e + j;
        const std::size_t ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
        t.emplace_back(gi, gj, cd(kr[ui][uj] - w * w * mr[ui][uj], 0.0));
        if (vert) {
          t.emplace_back(railDofs + gi, railDofs + gj,
                         ks[ui][uj] - w * w * ms[ui][uj] + support * fs[ui][uj]);
        }
      }
    }
  }
  const cd pad = vert ? cd(p_.padVerticalStiffness_N_m, w * p_.padVerticalDamping_Ns_m)
                      : cd(p_.padLateralStiffness_N_m, w * p_.padLateralDamping_Ns_m);
  for (int node = 0; node < nodes; ++node) {
    if (((node - mid - offset) % kElementsPerBay + kElementsPerBay) % kElementsPerBay != 0) {
      continue;
    }
    const int r = 2 * node;
    t.emplace_back(r, r, pad);
    if (vert) {
      const int s = railDofs + 2 * node;
      t.emplace_back(s, s, pad);
      t.emplace_back(r, s, -pad);
      t.emplace_back(s, r, -pad);
    }
  }
  Eigen::SparseMatrix<cd> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<cd>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) throw std::runtime_error("track: FE factorisation failed");
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
  f[2 * mid] = 1.0;
  const Eigen::VectorXcd u = lu.solve(f);
  return u[2 * mid];
}

}  // namespace railcosim::dynamics::track
