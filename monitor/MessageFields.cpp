#include "monitor/MessageFields.hpp"

#include "common/dds/PeerDirectory.hpp"

namespace railcosim::monitor {
namespace {

FieldValue numbers(const double* v, std::size_t n) {
  FieldValue list = FieldValue::list();
  for (std::size_t i = 0; i < n; ++i) list.push(FieldValue::number(v[i]));
  return list;
}

}  // namespace

std::string toString(msg::StepAction action) {
  switch (action) {
    case msg::BEGIN_STEP:
      return "BEGIN_STEP";
    case msg::ITERATE:
      return "ITERATE";
    case msg::ACCEPT_STEP:
      return "ACCEPT_STEP";
    case msg::FINISH:
      return "FINISH";
    case msg::ABORT:
      return "ABORT";
    case msg::CHECKPOINT:
      return "CHECKPOINT";
  }
  return "UNKNOWN";
}

FieldValue toFields(const msg::SampleHeader& m) {
  FieldValue v = FieldValue::structure();
  v.add("run_id", FieldValue::text(m.run_id().to_string()));
  v.add("step", FieldValue::integer(m.step()));
  v.add("iteration", m.iteration() == msg::INITIAL_ITERATION ? FieldValue::scalar("INITIAL")
                                                             : FieldValue::integer(m.iteration()));
  v.add("time_s", FieldValue::number(m.time_s()));
  return v;
}

FieldValue toFields(const msg::CaseDescription& m) {
  FieldValue v = FieldValue::structure();
  v.add("header", toFields(m.header()));
  v.add("schema_version", FieldValue::integer(m.schema_version()));
  v.add("case_name", FieldValue::text(m.case_name().to_string()));
  v.add("yaml_text", FieldValue::text(m.yaml_text()));
  return v;
}

FieldValue toFields(const msg::StepControl& m) {
  FieldValue v = FieldValue::structure();
  v.add("header", toFields(m.header()));
  v.add("dt_s", FieldValue::number(m.dt_s()));
  v.add("action", FieldValue::scalar(toString(m.action())));
  v.add("reason", FieldValue::text(m.reason().to_string()));
  return v;
}

FieldValue toFields(const msg::BodyKinematics& m) {
  FieldValue bodies = FieldValue::list();
  for (const auto& b : m.bodies()) {
    FieldValue body = FieldValue::structure();
    body.add("body", FieldValue::integer(b.body()));
    body.add("pos", numbers(b.pos().data(), b.pos().size()));
    body.add("vel", numbers(b.vel().data(), b.vel().size()));
    body.add("acc", numbers(b.acc().data(), b.acc().size()));
    bodies.push(std::move(body));
  }
  FieldValue v = FieldValue::structure();
  v.add("header", toFields(m.header()));
  v.add("bodies", std::move(bodies));
  return v;
}

FieldValue toFields(const msg::AeroLoads& m) {
  FieldValue bodies = FieldValue::list();
  for (const auto& b : m.bodies()) {
    FieldValue body = FieldValue::structure();
    body.add("body", FieldValue::integer(b.body()));
    body.add("force", numbers(b.force().data(), b.force().size()));
    body.add("moment", numbers(b.moment().data(), b.moment().size()));
    bodies.push(std::move(body));
  }
  FieldValue v = FieldValue::structure();
  v.add("header", toFields(m.header()));
  v.add("bodies", std::move(bodies));
  return v;
}

FieldValue toFields(const msg::NodeStatus& m) {
  FieldValue v = FieldValue::structure();
  v.add("header", toFields(m.header()));
  v.add("node", FieldValue::text(m.node().to_string()));
  v.add("role", FieldValue::scalar(dds::toString(m.role())));
  v.add("state", FieldValue::scalar(dds::toString(m.state())));
  v.add("message", FieldValue::text(m.message().to_string()));
  v.add("heartbeat", FieldValue::integer(static_cast<long long>(m.heartbeat())));
  v.add("wall_time_s", FieldValue::number(m.wall_time_s()));
  v.add("host", FieldValue::text(m.host().to_string()));
  v.add("pid", FieldValue::integer(m.pid()));
  return v;
}

FieldValue toFields(const msg::CouplingReport& m) {
  FieldValue v = FieldValue::structure();
  v.add("header", toFields(m.header()));
  v.add("iterations", FieldValue::integer(m.iterations()));
  v.add("converged", FieldValue::boolean(m.converged()));
  v.add("residual_kinematics_rel", FieldValue::number(m.residual_kinematics_rel()));
  v.add("residual_kinematics_abs", FieldValue::number(m.residual_kinematics_abs()));
  v.add("residual_loads_rel", FieldValue::number(m.residual_loads_rel()));
  v.add("residual_loads_abs", FieldValue::number(m.residual_loads_abs()));
  v.add("omega", FieldValue::number(m.omega()));
  v.add("qn_columns", FieldValue::integer(m.qn_columns()));
  v.add("wall_step_s", FieldValue::number(m.wall_step_s()));
  v.add("wall_fluid_s", FieldValue::number(m.wall_fluid_s()));
  v.add("wall_dynamics_s", FieldValue::number(m.wall_dynamics_s()));
  v.add("t_end_s", FieldValue::number(m.t_end_s()));
  return v;
}

FieldValue toFields(const msg::ChannelCatalog& m) {
  FieldValue channels = FieldValue::list();
  for (const auto& c : m.channels()) {
    FieldValue ch = FieldValue::structure();
    ch.add("name", FieldValue::text(c.name().to_string()));
    ch.add("unit", FieldValue::text(c.unit().to_string()));
    channels.push(std::move(ch));
  }
  FieldValue v = FieldValue::structure();
  v.add("header", toFields(m.header()));
  v.add("node", FieldValue::text(m.node().to_string()));
  v.add("channels", std::move(channels));
  return v;
}

FieldValue toFields(const msg::ChannelSample& m, const std::vector<std::string>* channelNames) {
  FieldValue values;
  if (channelNames != nullptr && channelNames->size() == m.values().size()) {
    values = FieldValue::structure();
    for (std::size_t i = 0; i < m.values().size(); ++i) {
      values.add((*channelNames)[i], FieldValue::number(m.values()[i]));
    }
  } else {
    values = numbers(m.values().data(), m.values().size());
  }
  FieldValue v = FieldValue::structure();
  v.add("header", toFields(m.header()));
  v.add("node", FieldValue::text(m.node().to_string()));
  v.add("values", std::move(values));
  return v;
}

}  // namespace railcosim::monitor
