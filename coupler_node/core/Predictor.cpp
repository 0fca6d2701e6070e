#include "coupler_node/core/Predictor.hpp"

#include <stdexcept>

namespace railcosim::coupler::core {

void Predictor::accept(const Eigen::VectorXd& value) {
  history_.push_front(value);
  if (history_.size() > 3) history_.pop_back();
}

Eigen::VectorXd Predictor::predict() const {
  if (history_.empty()) throw std::logic_error("Predictor::predict without accepted values");
  const std::size_t order = kind_ == PredictorKind::Constant ? 0
                            : kind_ == PredictorKind::Linear ? 1
                                                             : 2;
  const std::size_t usable = std::min(order, history_.size() - 1);
  if (usable == 0) return history_[0];
  if (usable == 1) return 2.0 * history_[0] - history_[1];
  return 3.0 * history_[0] - 3.0 * history_[1] + history_[2];
}

void Predictor::saveState(railcosim::core::StateWriter& out, const std::string& name) const {
  out.putInteger(name + ".history", static_cast<std::int64_t>(history_.size()));
  for (const auto& v : history_) out.put(name + ".value", v);
}

void Predictor::restoreState(railcosim::core::StateReader& in, const std::string& name, long size) {
  const auto n = in.integer(name + ".history");
  if (n < 0 || n > 3) in.fail("'" + name + ".history' holds " + std::to_string(n) + " values");
  history_.clear();
  for (std::int64_t i = 0; i < n; ++i) history_.push_back(in.vector(name + ".value", size));
}

}  // namespace railcosim::coupler::core
