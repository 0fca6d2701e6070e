#include "common/config/Excerpt.hpp"

#include <algorithm>
#include <cstdio>

namespace railcosim::config {
namespace {

std::string escaped(const std::string& s, std::size_t maxChars, bool* cut) {
  std::string out;
  out.reserve(std::min(s.size(), maxChars) + 8);
  *cut = false;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    std::string piece;
    if (c == '\n') {
      piece = "\\n";
    } else if (c == '\r') {
      piece = "\\r";
    } else if (c == '\t') {
      piece = "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      piece = buf;
    } else {
      piece = std::string(1, ch);
    }
    if (out.size() + piece.size() > maxChars) {
      *cut = true;
      break;
    }
    out += piece;
  }
  return out;
}

}  // namespace

std::string quoted(const std::string& value, std::size_t maxChars) {
  bool cut = false;
  const std::string body = escaped(value, maxChars, &cut);
  if (cut) return "'" + body + "...' (" + std::to_string(value.size()) + " characters)";
  return "'" + body + "'";
}

std::string oneLine(const std::string& message, std::size_t maxChars) {
  bool cut = false;
  std::string out = escaped(message, maxChars, &cut);
  if (cut) out += " [...]";
  return out;
}

}  // namespace railcosim::config
