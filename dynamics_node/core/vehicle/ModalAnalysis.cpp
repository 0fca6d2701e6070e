#include "dynamics_node/core/vehicle/ModalAnalysis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

namespace railcosim::dynamics::vehicle {
namespace {

enum class BodyKind { CarBody, Bogie, Wheelset, AxleBox, Rail, Slab };

struct CoordinateLabel {
  int body = -1;      // index into bodies
  int component = 0;  // 1..5 (y, z, roll, pitch, yaw)
};

struct BodyLabel {
  BodyKind kind = BodyKind::AxleBox;
  int car = -1, index = 0;
  int frame = -1;
};

/// Running-gear energy share from which a car-body lateral mode is called hunting. The pure
/// suspension modes of the paper car hold below 10 % there, its car-body hunting modes 35–60 %.
constexpr double kHuntingShare = 0.25;

/// Which body and which of its components each position coordinate belongs to.
struct CoordinateLabels {
  std::vector<BodyLabel> bodies;
  std::vector<CoordinateLabel> label;  ///< per position coordinate

  void addBody(const MultibodySystem& sys, BodyKind k, int car, int index, int frame) {
    bodies.push_back(BodyLabel{k, car, index, frame});
    const auto& dof = sys.frames()[static_cast<std::size_t>(frame)].dof;
    for (int c = 1; c < 6; ++c) {
      const int i = dof[static_cast<std::size_t>(c)];
      if (i >= 0)
        label[static_cast<std::size_t>(i)] =
            CoordinateLabel{static_cast<int>(bodies.size()) - 1, c};
    }
  }
};

/// The bodies of one car: car body, bogies, wheelsets and the track under them.
void labelCar(const MultibodySystem& sys, const TrainLayout::Car& car, int c, CoordinateLabels& l) {
  l.addBody(sys, BodyKind::CarBody, c, 0, car.body);
  for (int b = 0; b < 2; ++b) {
    l.addBody(sys, BodyKind::Bogie, c, b + 1, car.bogies[static_cast<std::size_t>(b)]);
  }
  for (int w = 0; w < 4; ++w) {
    const int frame =
        sys.wheelsets()[static_cast<std::size_t>(car.wheelsets[static_cast<std::size_t>(w)])].frame;
    l.addBody(sys, BodyKind::Wheelset, c, w + 1, frame);
    for (std::size_t side = 0; side < 2; ++side) {
      const auto ws = static_cast<std::size_t>(w);
      if (car.rails[ws][side] >= 0) {
        l.addBody(sys, BodyKind::Rail, c, 2 * w + static_cast<int>(side) + 1, car.rails[ws][side]);
      }
      if (car.slabs[ws][side] >= 0) {
        l.addBody(sys, BodyKind::Slab, c, 2 * w + static_cast<int>(side) + 1, car.slabs[ws][side]);
      }
    }
  }
}

CoordinateLabels labelCoordinates(const MultibodySystem& sys, const TrainLayout& layout) {
  const int nq = sys.nq();
  CoordinateLabels l;
  l.label.resize(static_cast<std::size_t>(nq));
  for (std::size_t c = 0; c < layout.cars.size(); ++c) {
    labelCar(sys, layout.cars[c], static_cast<int>(c), l);
  }
  // Remaining coordinates: axle-box pitch (one body each; car from position order).
  for (int i = 0; i < nq; ++i) {
    if (l.label[static_cast<std::size_t>(i)].body < 0) {
      l.bodies.push_back(BodyLabel{BodyKind::AxleBox, -1, i, -1});
      l.label[static_cast<std::size_t>(i)] =
          CoordinateLabel{static_cast<int>(l.bodies.size()) - 1, 4};
    }
  }
  return l;
}

/// The state indices without the cyclic spin angles.
std::vector<int> nonCyclicStates(const MultibodySystem& sys) {
  std::vector<int> keep;
  for (int i = 0; i < sys.stateSize(); ++i) {
    if (std::find(sys.cyclic().begin(), sys.cyclic().end(), i) == sys.cyclic().end()) {
      keep.push_back(i);
    }
  }
  return keep;
}

/// Kinetic energies m_i|q_i|² of one eigenvector's position part, per coordinate and per body.
struct ModeEnergy {
  std::vector<double> coordShare;
  std::vector<std::complex<double>> q;  ///< eigenvector per position coordinate
  std::vector<double> bodyShare;
  double total = 0.0;
};

ModeEnergy modeEnergy(const MultibodySystem& sys, const CoordinateLabels& l,
                      const std::vector<int>& keep, const Eigen::MatrixXcd& vectors, int k) {
  const int nq = sys.nq(), m = static_cast<int>(keep.size());
  ModeEnergy en;
  en.coordShare.assign(static_cast<std::size_t>(nq), 0.0);
  en.q.assign(static_cast<std::size_t>(nq), 0.0);
  en.bodyShare.assign(l.bodies.size(), 0.0);
  for (int a = 0; a < m; ++a) {
    const int i = keep[static_cast<std::size_t>(a)];
    if (i >= nq) continue;
    en.q[static_cast<std::size_t>(i)] = vectors(a, k);
    const double e =
        sys.inertia()[static_cast<std::size_t>(i)] * std::norm(en.q[static_cast<std::size_t>(i)]);
    en.coordShare[static_cast<std::size_t>(i)] = e;
    en.bodyShare[static_cast<std::size_t>(l.label[static_cast<std::size_t>(i)].body)] += e;
    en.total += e;
  }
  return en;
}

/// Description of a mode dominated by `body`: comp and amp are its components' energies and
/// amplitudes (index 1..5), dom the largest, bodyTotal their sum (1 if zero).
std::string describe(const BodyLabel& body, const std::array<double, 6>& comp,
                     const std::array<std::complex<double>, 6>& amp, int dom, double bodyTotal,
                     double runningGearShare) {
  std::string what;
  char buf[96];
  switch (body.kind) {
    case BodyKind::CarBody: {
      const char* names[6] = {"", "lateral", "bounce", "roll", "pitch", "yaw"};
      what = names[dom];
      if ((dom == 1 || dom == 3) && comp[1] / bodyTotal > 0.05 && comp[3] / bodyTotal > 0.05) {
        // Roll centre height above the CG where the lateral motion vanishes: y − φ z = 0.
        const double zc = (amp[1] / amp[3]).real();
        what = zc < 0.0 ? "lower sway" : "upper sway";
      }
      const bool lateralMotion = dom == 1 || dom == 3 || dom == 5;
      if (lateralMotion && runningGearShare >= kHuntingShare) {
        std::snprintf(buf, sizeof buf, "car %d body hunting (%s)", body.car, what.c_str());
      } else {
        std::snprintf(buf, sizeof buf, "car %d body %s", body.car, what.c_str());
      }
      break;
    }
    case BodyKind::Bogie: {
      const char* names[6] = {"", "lateral", "bounce", "roll", "pitch", "yaw"};
      std::snprintf(buf, sizeof buf, "car %d bogie %d %s", body.car, body.index, names[dom]);
      break;
    }
    case BodyKind::Wheelset: {
      const char* names[6] = {"", "lateral", "vertical", "roll", "spin", "yaw"};
      const bool hunting = comp[1] / bodyTotal > 0.1 && comp[5] / bodyTotal > 0.1;
      std::snprintf(buf, sizeof buf, "car %d wheelset %d %s", body.car, body.index,
                    hunting ? "lateral-yaw (kinematic)" : names[dom]);
      break;
    }
    case BodyKind::Rail:
    case BodyKind::Slab: {
      const int w = (body.index - 1) / 2 + 1;
      const char* side = (body.index - 1) % 2 == 0 ? "left" : "right";
      std::snprintf(buf, sizeof buf, "car %d wheelset %d %s %s %s", body.car, w, side,
                    body.kind == BodyKind::Rail ? "rail" : "slab",
                    dom == 1 ? "lateral" : "vertical");
      break;
    }
    case BodyKind::AxleBox:
      std::snprintf(buf, sizeof buf, "axle box pitch (coordinate %d)", body.index);
      break;
  }
  return buf;
}

/// Shares, dominant body and description of the mode with the energies en.
void classify(const CoordinateLabels& l, const ModeEnergy& en, Mode& mode) {
  const auto& bodyShare = en.bodyShare;
  const double total = en.total;
  const auto best = static_cast<std::size_t>(std::max_element(bodyShare.begin(), bodyShare.end()) -
                                             bodyShare.begin());
  mode.share = total > 0.0 ? bodyShare[best] / total : 0.0;
  double runningGear = 0.0;
  for (std::size_t b = 0; b < l.bodies.size(); ++b) {
    if (l.bodies[b].kind == BodyKind::Bogie || l.bodies[b].kind == BodyKind::Wheelset) {
      runningGear += bodyShare[b];
    }
  }
  mode.runningGearShare = total > 0.0 ? runningGear / total : 0.0;
  const BodyLabel& body = l.bodies[best];
  mode.car = body.car;
  std::array<double, 6> comp{};
  std::array<std::complex<double>, 6> amp{};
  for (std::size_t i = 0; i < l.label.size(); ++i) {
    if (l.label[i].body == static_cast<int>(best)) {
      const int c = l.label[i].component;
      comp[static_cast<std::size_t>(c)] = en.coordShare[i];
      amp[static_cast<std::size_t>(c)] = en.q[i];
    }
  }
  const auto dom = static_cast<int>(std::max_element(comp.begin(), comp.end()) - comp.begin());
  const double bodyTotal = bodyShare[best] > 0.0 ? bodyShare[best] : 1.0;
  mode.description = describe(body, comp, amp, dom, bodyTotal, mode.runningGearShare);
}

}  // namespace

std::vector<Mode> ModalAnalysis::compute(const MultibodySystem& sys, const TrainLayout& layout,
                                         const Eigen::MatrixXd& jacobian) {
  const CoordinateLabels labels = labelCoordinates(sys, layout);
  const std::vector<int> keep = nonCyclicStates(sys);
  const int m = static_cast<int>(keep.size());
  Eigen::MatrixXd A(m, m);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) {
      A(a, b) = jacobian(keep[static_cast<std::size_t>(a)], keep[static_cast<std::size_t>(b)]);
    }
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  const double pi = std::acos(-1.0);
  std::vector<Mode> modes;
  for (int k = 0; k < m; ++k) {
    const std::complex<double> lambda = es.eigenvalues()[k];
    if (lambda.imag() <= 1e-6) continue;
    Mode mode;
    mode.frequency_Hz = std::abs(lambda) / (2.0 * pi);
    mode.dampedFrequency_Hz = lambda.imag() / (2.0 * pi);
    mode.dampingRatio = -lambda.real() / std::abs(lambda);
    classify(labels, modeEnergy(sys, labels, keep, es.eigenvectors(), k), mode);
    modes.push_back(mode);
  }
  std::sort(modes.begin(), modes.end(),
            [](const Mode& a, const Mode& b) { return a.frequency_Hz < b.frequency_Hz; });
  return modes;
}

}  // namespace railcosim::dynamics::vehicle
