#include "monitor/TopView.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "common/config/CaseDocument.hpp"
#include "common/config/SharedCaseReader.hpp"
#include "common/dds/PeerDirectory.hpp"

namespace railcosim::monitor {
namespace {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  return buf;
}

std::string clock(SystemTime t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  localtime_r(&tt, &tm);
  char buf[16];
  std::strftime(buf, sizeof(buf), "%H:%M:%S", &tm);
  return buf;
}

std::string duration(double s) {
  if (!(s >= 0) || s > 1e7) return "-";
  const long total = static_cast<long>(s + 0.5);
  if (total < 60) return format("%.1f s", s);
  return format("%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
}

double secondsBetween(SystemTime a, SystemTime b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

TopView::TopView(std::string runPattern, int domain)
    : pattern_(std::move(runPattern)),
      fixedRun_(pattern_.find_first_of("*?") == std::string::npos),
      domain_(domain) {
  if (fixedRun_) run_ = pattern_;
}

bool TopView::accept(const std::string& runId, bool fromCoupler) {
  if (run_.empty() && fromCoupler) run_ = runId;
  return !run_.empty() && runId == run_;
}

void TopView::onCase(const msg::CaseDescription& c) {
  // The coupler publishes the absolute path; the view shows the file name.
  caseName_ = std::filesystem::path(c.case_name().to_string()).filename().string();
  try {
    const auto doc = config::CaseDocument::fromText(c.yaml_text(), "railcosim/case");
    bodies_ = config::SharedCaseReader::read(doc).train.bodyNames();
  } catch (const std::exception&) {
    bodies_.clear();  // names fall back to body<i>; the coupler validates the case, not us
  }
}

void TopView::onReport(const Timed<msg::CouplingReport>& r) {
  const auto& m = r.sample;
  if (last_ && m.header().step() < last_->header().step()) return;  // late history
  last_ = m;
  ++reports_;
  iterations_ += m.iterations();
  if (!m.converged()) ++notConverged_;
  recent_.push_back(m.iterations());
  while (recent_.size() > 12) recent_.pop_front();
  marks_.push_back({r.written, m.header().step(), m.header().time_s()});
  // Rates over the last 3 s of reports.
  while (marks_.size() > 2 && secondsBetween(marks_.front().written, r.written) > 3.0) {
    marks_.pop_front();
  }
}

void TopView::onLoads(const msg::AeroLoads& loads) {
  if (!loads_ || loads.header().step() >= loads_->header().step()) loads_ = loads;
}

void TopView::onSolved(const msg::BodyKinematics& k) {
  if (!solved_ || k.header().step() >= solved_->header().step()) solved_ = k;
}

void TopView::onApplied(const msg::BodyKinematics& k) {
  if (!applied_ || k.header().step() >= applied_->header().step()) applied_ = k;
}

const NodeRow* TopView::coupler() const {
  for (const auto& n : nodes_) {
    if (n.role == msg::ROLE_COUPLER) return &n;
  }
  return nullptr;
}

bool TopView::runEnded() const {
  const NodeRow* c = coupler();
  return c != nullptr && (c->state == msg::STATE_FINISHED || c->state == msg::STATE_ABORTED ||
                          c->state == msg::STATE_ERROR);
}

std::string TopView::bodyName(std::size_t i) const {
  return i < bodies_.size() ? bodies_[i] : "body" + std::to_string(i);
}

std::string TopView::render(SystemTime now) const {
  std::string out;
  const NodeRow* c = coupler();
  out += format("railcosim top   run %s   domain %d   case %s   state %s   %s\n",
                run_.empty() ? ("(waiting, pattern " + pattern_ + ")").c_str() : run_.c_str(),
                domain_, caseName_.empty() ? "-" : caseName_.c_str(),
                c ? dds::toString(c->state).c_str() : "-", clock(now).c_str());
  out += last_ ? progressText(c, now) : "waiting for the first coupling report ...\n";
  out += "\n";
  out += loadsText();
  out += "\n";
  out += motionsText();
  out += "\nnodes\n";
  out += nodes_.empty() ? std::string("(none heard yet)\n") : NodeTable::render(nodes_, now, false);
  return out;
}

std::string TopView::progressText(const NodeRow* c, SystemTime now) const {
  std::string out;
  const auto& r = *last_;
  const double t = r.header().time_s();
  const double tEnd = r.t_end_s();
  const double frac = tEnd > 0 ? std::clamp(t / tEnd, 0.0, 1.0) : 0.0;
  const int width = 40;
  const int filled = static_cast<int>(frac * width + 0.5);
  out += format("step %u   time %.4f / %.4f s   [%s%s] %5.1f %%\n", r.header().step(), t, tEnd,
                std::string(static_cast<std::size_t>(filled), '#').c_str(),
                std::string(static_cast<std::size_t>(width - filled), '.').c_str(), 100.0 * frac);
  std::string rate = "-", eta = "-";
  if (marks_.size() >= 2) {
    const double dw = secondsBetween(marks_.front().written, marks_.back().written);
    const double ds = marks_.back().step - marks_.front().step;
    const double dt = marks_.back().time_s - marks_.front().time_s;
    if (dw > 0 && ds > 0) {
      rate = format("%.0f steps/s, %.3f simulated s per wall s", ds / dw, dt / dw);
      if (dt > 0) eta = duration((tEnd - t) * dw / dt);
    }
  }
  const double wall = c ? c->wall_time_s + NodeTable::age_s(*c, now) : 0.0;
  out += format("speed %s   ETA %s   wall %s\n", rate.c_str(), eta.c_str(),
                c ? duration(wall).c_str() : "-");
  out += format(
      "iterations %u (%s) in the last step   mean %.2f over %zu steps seen, %zu not "
      "converged   recent:",
      r.iterations(), r.converged() ? "converged" : "NOT converged",
      reports_ ? static_cast<double>(iterations_) / reports_ : 0.0, reports_, notConverged_);
  for (auto n : recent_) out += format(" %u", n);
  out += "\n";
  out += format("residuals  kinematics rel %.3e abs %.3e   loads rel %.3e abs %.3e N\n",
                r.residual_kinematics_rel(), r.residual_kinematics_abs(), r.residual_loads_rel(),
                r.residual_loads_abs());
  out += format(
      "omega %.4g   IQN-ILS columns %u   wall per step %.2f ms (fluid %.2f, dynamics "
      "%.2f)\n",
      r.omega(), r.qn_columns(), 1e3 * r.wall_step_s(), 1e3 * r.wall_fluid_s(),
      1e3 * r.wall_dynamics_s());
  return out;
}

std::string TopView::loadsText() const {
  if (!loads_) return "loads  none yet on railcosim/loads/applied\n";
  std::string out = format("loads  railcosim/loads/applied, step %u\n", loads_->header().step());
  out += format("%-12s %12s %12s %12s %12s %12s %12s\n", "CAR", "Fx[N]", "Fy[N]", "Fz[N]",
                "Mx[N*m]", "My[N*m]", "Mz[N*m]");
  for (const auto& b : loads_->bodies()) {
    out += format("%-12s %12.2f %12.2f %12.2f %12.2f %12.2f %12.2f\n", bodyName(b.body()).c_str(),
                  b.force()[0], b.force()[1], b.force()[2], b.moment()[0], b.moment()[1],
                  b.moment()[2]);
  }
  return out;
}

std::string TopView::motionsText() const {
  const auto& k = solved_ ? solved_ : applied_;
  if (!k) return "motions  none yet on railcosim/kinematics/solved\n";
  std::string out = format("motions  railcosim/kinematics/%s, step %u\n",
                           solved_ ? "solved" : "applied", k->header().step());
  out += format("%-12s %10s %10s %10s %10s %10s %10s %10s %10s\n", "CAR", "y[mm]", "z[mm]",
                "roll[mrad]", "pitch[mrad]", "yaw[mrad]", "vz[m/s]", "ay[m/s2]", "az[m/s2]");
  for (const auto& b : k->bodies()) {
    out += format("%-12s %10.3f %10.3f %10.3f %11.3f %10.3f %10.4f %10.4f %10.4f\n",
                  bodyName(b.body()).c_str(), 1e3 * b.pos()[1], 1e3 * b.pos()[2], 1e3 * b.pos()[3],
                  1e3 * b.pos()[4], 1e3 * b.pos()[5], b.vel()[2], b.acc()[1], b.acc()[2]);
  }
  return out;
}

}  // namespace railcosim::monitor
