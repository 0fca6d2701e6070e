#include "dynamics_node/io/IrregularityCsv.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace railcosim::dynamics::io {
namespace {

const char* const kFields[] = {"x_m", "vertical_m", "alignment_m", "crosslevel_m", "gauge_m"};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

bool blankOrComment(const std::string& line) {
  return trim(line).empty() || trim(line)[0] == '#';
}

/// The lines of one CSV file with their numbers, for errors naming file and line.
class CsvLines {
 public:
  CsvLines(std::istream& in, const std::string& name) : in_(in), name_(name) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("irregularity file '" + name_ + "' line " +
                                std::to_string(lineNo_) + ": " + what);
  }

  /// Reads past blank and comment lines to the header and checks it.
  void readHeader() {
    do {
      if (!std::getline(in_, line_)) {
        lineNo_ = 1;
        fail(std::string("empty; expected the header ") + IrregularityCsv::kHeader);
      }
      ++lineNo_;
    } while (blankOrComment(line_));
    std::stringstream hs(line_);
    std::string cell;
    int i = 0;
    while (std::getline(hs, cell, ',')) {
      if (i >= 5 || trim(cell) != kFields[i]) {
        fail(std::string("header must be exactly ") + IrregularityCsv::kHeader);
      }
      ++i;
    }
    if (i != 5) fail(std::string("header must be exactly ") + IrregularityCsv::kHeader);
  }

  /// The next data row as 5 finite numbers; false at the end of the file.
  bool readRow(double (&row)[5]) {
    while (std::getline(in_, line_)) {
      ++lineNo_;
      if (blankOrComment(line_)) continue;
      parseRow(row);
      return true;
    }
    return false;
  }

 private:
  void parseRow(double (&row)[5]) const {
    std::stringstream ls(line_);
    std::string cell;
    int i = 0;
    while (std::getline(ls, cell, ',')) {
      if (i >= 5) fail("more than 5 fields");
      const std::string t = trim(cell);
      char* end = nullptr;
      row[i] = std::strtod(t.c_str(), &end);
      if (t.empty() || *end != '\0' || !std::isfinite(row[i])) {
        fail(std::string("field ") + kFields[i] + " is not a finite number: '" + t + "'");
      }
      ++i;
    }
    if (i != 5) fail("expected 5 fields (" + std::string(IrregularityCsv::kHeader) + ")");
  }

  std::istream& in_;
  const std::string& name_;
  std::string line_;
  int lineNo_ = 0;
};

/// The mean step of x [m]; throws unless every step is within 1e-6 of it.
double uniformStep(const std::vector<double>& x, const std::string& name) {
  const double dx = (x.back() - x.front()) / static_cast<double>(x.size() - 1);
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (std::fabs((x[i] - x[i - 1]) - dx) > 1e-6 * dx + 1e-9) {
      throw std::invalid_argument("irregularity file '" + name +
                                  "': x_m must be uniformly spaced (row " + std::to_string(i + 1) +
                                  " has step " + std::to_string(x[i] - x[i - 1]) + " m, mean " +
                                  std::to_string(dx) + " m); resample the data first");
    }
  }
  return dx;
}

}  // namespace

track::IrregularitySample IrregularityCsv::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("irregularity file '" + path + "': cannot be opened");
  return read(in, path);
}

track::IrregularitySample IrregularityCsv::read(std::istream& in, const std::string& name) {
  CsvLines lines(in, name);
  lines.readHeader();
  std::vector<double> x;
  std::array<std::vector<double>, 4> v;
  double row[5];
  while (lines.readRow(row)) {
    if (!x.empty() && !(row[0] > x.back())) lines.fail("x_m must be strictly increasing");
    x.push_back(row[0]);
    for (int c = 0; c < 4; ++c) v[static_cast<std::size_t>(c)].push_back(row[c + 1]);
  }
  if (x.size() < 4) {
    throw std::invalid_argument("irregularity file '" + name + "': needs at least 4 rows");
  }
  const double dx = uniformStep(x, name);
  return track::IrregularitySample::measured(x.front(), dx, std::move(v));
}

void IrregularityCsv::write(const track::IrregularitySample& s, std::ostream& out) {
  out << kHeader << '\n';
  char buf[160];
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.6f,%.9e,%.9e,%.9e,%.9e\n", s.x0_m + i * s.dx_m, s.value[0][i],
                  s.value[1][i], s.value[2][i], s.value[3][i]);
    out << buf;
  }
}

}  // namespace railcosim::dynamics::io
