#pragma once

#include <filesystem>
#include <fstream>

namespace railcosim::io {

/// Opens a CSV results file for writing with the precision every node's CSV files use (10
/// significant digits); throws std::runtime_error "cannot write <path>" if it cannot be opened.
std::ofstream openCsv(const std::filesystem::path& path);

}  // namespace railcosim::io
