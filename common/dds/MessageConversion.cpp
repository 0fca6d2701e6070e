#include "common/dds/MessageConversion.hpp"

#include <cmath>

#include "common/dds/SampleError.hpp"

namespace railcosim::dds {
namespace {

template <class Entries>
void checkCount(const Entries& entries, std::size_t expected, const std::string& topic,
                const msg::SampleHeader& h) {
  if (entries.size() != expected) {
    throw SampleError(topic + " (" + describe(h) + "): has " + std::to_string(entries.size()) +
                      " bodies, the case has " + std::to_string(expected));
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].body() != i) {
      throw SampleError(topic + " (" + describe(h) + "): bodies[" + std::to_string(i) +
                        "].body is " + std::to_string(entries[i].body()) +
                        "; bodies must be listed in index order 0.." +
                        std::to_string(expected - 1));
    }
  }
}

template <std::size_t N>
void checkFinite(const std::array<double, N>& a, const std::string& topic,
                 const msg::SampleHeader& h, std::size_t body, const char* field) {
  for (std::size_t i = 0; i < N; ++i) {
    if (!std::isfinite(a[i])) {
      throw SampleError(topic + " (" + describe(h) + "): bodies[" + std::to_string(body) + "]." +
                        field + "[" + std::to_string(i) + "] is not a finite number");
    }
  }
}

}  // namespace

msg::SampleHeader makeHeader(const std::string& runId, std::uint32_t step, std::uint32_t iteration,
                             double time_s) {
  msg::SampleHeader h;
  h.run_id(runId);
  h.step(step);
  h.iteration(iteration);
  h.time_s(time_s);
  return h;
}

std::string describe(const msg::SampleHeader& h) {
  if (h.iteration() == msg::INITIAL_ITERATION) return "initial state";
  return "step " + std::to_string(h.step()) + ", iteration " + std::to_string(h.iteration());
}

msg::BodyKinematics toMessage(const core::KinematicsSet& set, const msg::SampleHeader& header) {
  msg::BodyKinematics m;
  m.header(header);
  m.bodies().resize(set.size());
  for (std::size_t b = 0; b < set.size(); ++b) {
    auto& s = m.bodies()[b];
    s.body(static_cast<uint32_t>(b));
    for (int i = 0; i < 6; ++i) {
      s.pos()[static_cast<std::size_t>(i)] = set[b].pos[i];
      s.vel()[static_cast<std::size_t>(i)] = set[b].vel[i];
      s.acc()[static_cast<std::size_t>(i)] = set[b].acc[i];
    }
  }
  return m;
}

msg::AeroLoads toMessage(const core::LoadSet& set, const msg::SampleHeader& header) {
  msg::AeroLoads m;
  m.header(header);
  m.bodies().resize(set.size());
  for (std::size_t b = 0; b < set.size(); ++b) {
    auto& l = m.bodies()[b];
    l.body(static_cast<uint32_t>(b));
    for (int i = 0; i < 3; ++i) {
      l.force()[static_cast<std::size_t>(i)] = set[b].force[i];
      l.moment()[static_cast<std::size_t>(i)] = set[b].moment[i];
    }
  }
  return m;
}

core::KinematicsSet fromMessage(const msg::BodyKinematics& m, std::size_t expectedBodies,
                                const std::string& topic) {
  checkCount(m.bodies(), expectedBodies, topic, m.header());
  core::KinematicsSet set(expectedBodies);
  for (std::size_t b = 0; b < expectedBodies; ++b) {
    const auto& s = m.bodies()[b];
    checkFinite(s.pos(), topic, m.header(), b, "pos");
    checkFinite(s.vel(), topic, m.header(), b, "vel");
    checkFinite(s.acc(), topic, m.header(), b, "acc");
    for (int i = 0; i < 6; ++i) {
      set[b].pos[i] = s.pos()[static_cast<std::size_t>(i)];
      set[b].vel[i] = s.vel()[static_cast<std::size_t>(i)];
      set[b].acc[i] = s.acc()[static_cast<std::size_t>(i)];
    }
  }
  return set;
}

core::LoadSet fromMessage(const msg::AeroLoads& m, std::size_t expectedBodies,
                          const std::string& topic) {
  checkCount(m.bodies(), expectedBodies, topic, m.header());
  core::LoadSet set(expectedBodies);
  for (std::size_t b = 0; b < expectedBodies; ++b) {
    const auto& l = m.bodies()[b];
    checkFinite(l.force(), topic, m.header(), b, "force");
    checkFinite(l.moment(), topic, m.header(), b, "moment");
    for (int i = 0; i < 3; ++i) {
      set[b].force[i] = l.force()[static_cast<std::size_t>(i)];
      set[b].moment[i] = l.moment()[static_cast<std::size_t>(i)];
    }
  }
  return set;
}

}  // namespace railcosim::dds
