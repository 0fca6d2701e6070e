#pragma once

#include <cstdint>
#include <string>

#include "Railcosim.h"
#include "common/core/BodySets.hpp"
#include "common/core/ChannelInfo.hpp"

namespace railcosim::dds {

msg::SampleHeader makeHeader(const std::string& runId, std::uint32_t step, std::uint32_t iteration,
                             double time_s);

msg::BodyKinematics toMessage(const core::KinematicsSet& set, const msg::SampleHeader& header);
msg::AeroLoads toMessage(const core::LoadSet& set, const msg::SampleHeader& header);

/// Converts and validates: exactly expectedBodies entries, body indices 0..n-1 in order, every
/// value finite. Throws SampleError naming the topic and field otherwise.
core::KinematicsSet fromMessage(const msg::BodyKinematics& m, std::size_t expectedBodies,
                                const std::string& topic);
core::LoadSet fromMessage(const msg::AeroLoads& m, std::size_t expectedBodies,
                          const std::string& topic);

/// "step 3, iteration 2" (or "initial state") for messages.
std::string describe(const msg::SampleHeader& h);

}  // namespace railcosim::dds
