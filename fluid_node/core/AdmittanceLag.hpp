#pragma once

namespace railcosim::fluid::core {

/// First-order lag τ dF/dt = g(t) − F of a quasi-steady load g, integrated exactly for g
/// linear over each step (first-order hold), so the result does not depend on the step size
/// beyond O(Δt²) in g. τ = 0 passes g through.
class AdmittanceLag {
 public:
  explicit AdmittanceLag(double timeConstant_s = 0.0) : tau_s_(timeConstant_s) {}

  /// Starts in equilibrium with g.
  void reset(double g) {
    output_ = g;
    lastInput_ = g;
  }
  /// Advances by dt with the new quasi-steady value g; returns the lagged value.
  double update(double g, double dt_s);
  double output() const { return output_; }
  double lastInput() const { return lastInput_; }
  /// Restart: the saved output and last input.
  void restore(double output, double lastInput) {
    output_ = output;
    lastInput_ = lastInput;
  }

 private:
  double tau_s_;
  double output_ = 0.0;
  double lastInput_ = 0.0;
};

}  // namespace railcosim::fluid::core
