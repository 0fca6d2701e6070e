#include "common/config/CaseKey.hpp"

#include <sstream>

namespace railcosim::config {

std::string CaseKey::typeText() const {
  std::ostringstream os;
  switch (kind) {
    case Kind::Number:
      return bounds.describe();
    case Kind::Integer:
      os << "an integer in [" << minInt << ", " << maxInt << "]";
      return os.str();
    case Kind::Bool:
      return "true or false";
    case Kind::String:
      return "a string";
    case Kind::Enum:
      os << "one of ";
      for (std::size_t i = 0; i < allowed.size(); ++i)
        os << (i ? ", " : "") << '`' << allowed[i] << '`';
      return os.str();
    case Kind::Section:
      return "a mapping";
    case Kind::List:
      os << "a list of " << minInt << ".." << maxInt << " mappings";
      return os.str();
  }
  return "";
}

std::string CaseKey::defaultText() const {
  if (required) return "required";
  if (!defaultNote.empty()) return defaultNote;
  std::ostringstream os;
  switch (kind) {
    case Kind::Number:
      os << defaultNumber;
      return os.str();
    case Kind::Integer:
      os << defaultInt;
      return os.str();
    case Kind::Bool:
      return defaultBool ? "true" : "false";
    case Kind::String:
    case Kind::Enum:
      return defaultString.empty() ? "(empty)" : "`" + defaultString + "`";
    case Kind::Section:
    case Kind::List:
      return "optional";
  }
  return "";
}

}  // namespace railcosim::config
