#include "common/io/OpenCsv.hpp"

#include <iomanip>
#include <stdexcept>

namespace railcosim::io {

std::ofstream openCsv(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << std::setprecision(10);
  return out;
}

}  // namespace railcosim::io
