#include "common/dds/TrustedSenders.hpp"

#include <algorithm>
#include <sstream>

namespace railcosim::dds {

void TrustedSenders::bind(const std::vector<Prefix>& participants) {
  std::lock_guard<std::mutex> lock(mutex_);
  trusted_ = participants;
  bound_.store(true);
}

bool TrustedSenders::admits(const Guid& writer) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!bound_.load()) return true;
  return std::find(trusted_.begin(), trusted_.end(), writer.guidPrefix) != trusted_.end();
}

bool TrustedSenders::firstRefusal(const Guid& writer, const std::string& topic) {
  std::lock_guard<std::mutex> lock(mutex_);
  return refused_.insert(participantText(writer.guidPrefix) + " " + topic).second;
}

std::string participantText(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  std::ostringstream os;
  os << prefix;
  return os.str();
}

}  // namespace railcosim::dds
