#include "coupler_node/output/ResultsWriter.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <stdexcept>
#include <system_error>

#include "common/core/CheckpointError.hpp"
#include "coupler_node/core/AtomicFile.hpp"
#include "coupler_node/core/ResultsWriteError.hpp"

namespace railcosim::coupler::output {
namespace {

// ",<v>" with the shortest text that reads back to the same double (so reruns can be compared
// bit for bit).
void put(std::string& row, double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  row += ',';
  row.append(buf.data(), static_cast<std::size_t>(res.ptr - buf.data()));
}

const std::array<const char*, 18> kKinematicsColumns = {
    "x_m",     "y_m",     "z_m",     "roll_rad",     "pitch_rad",     "yaw_rad",
    "vx_m_s",  "vy_m_s",  "vz_m_s",  "vroll_rad_s",  "vpitch_rad_s",  "vyaw_rad_s",
    "ax_m_s2", "ay_m_s2", "az_m_s2", "aroll_rad_s2", "apitch_rad_s2", "ayaw_rad_s2"};
const std::array<const char*, 18> kKinematicsUnits = {
    "m",     "m",     "m",     "rad",   "rad",   "rad",   "m/s",     "m/s",     "m/s",
    "rad/s", "rad/s", "rad/s", "m/s^2", "m/s^2", "m/s^2", "rad/s^2", "rad/s^2", "rad/s^2"};
const std::array<const char*, 6> kLoadColumns = {"fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm"};
const std::array<const char*, 6> kLoadUnits = {"N", "N", "N", "N*m", "N*m", "N*m"};

const std::filesystem::path& createdFolder(const std::filesystem::path& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw core::ResultsWriteError(directory, ec.value(), " (creating the results folder)");
  return directory;
}

/// A whole small file written and closed, checked.
void writeWholeFile(const std::filesystem::path& p, const std::string& text) {
  core::CheckedAppendFile out(p);
  out.append(text);
  out.close();
}

}  // namespace

ResultsWriter::ResultsWriter(const std::filesystem::path& directory,
                             std::vector<std::string> bodies)
    : directory_(createdFolder(directory)),
      bodies_(std::move(bodies)),
      reserve_(directory_ / kReserveFile, kReserveBytes),
      timeseries_(directory_ / "timeseries.csv"),
      iterations_(directory_ / "iterations.csv"),
      residuals_(directory_ / "residuals.csv") {
  iterations_.append(
      "step,time_s,iterations,converged,kinematics_rel,kinematics_abs,loads_rel,"
      "loads_abs,omega,qn_columns,wall_fluid_s,wall_dynamics_s,wall_coupler_s,"
      "wall_step_s\n");
  residuals_.append(
      "step,iteration,kinematics_rel,kinematics_abs,loads_rel,loads_abs,omega,"
      "qn_columns,wall_fluid_s,wall_dynamics_s\n");
}

ResultsWriter::ResultsWriter(const std::filesystem::path& directory,
                             std::vector<std::string> bodies,
                             std::vector<core::ChannelColumn> channels, const Positions& at)
    : directory_(directory),
      bodies_(std::move(bodies)),
      channels_(std::move(channels)),
      reserve_(directory_ / kReserveFile, kReserveBytes),
      timeseries_(core::CheckedAppendFile::openExisting(directory_ / "timeseries.csv")),
      iterations_(core::CheckedAppendFile::openExisting(directory_ / "iterations.csv")),
      residuals_(core::CheckedAppendFile::openExisting(directory_ / "residuals.csv")),
      headersWritten_(true),
      resumeAt_(at) {
  const auto check = [](const core::CheckedAppendFile& f, std::uint64_t want) {
    if (f.size() < want) {
      throw railcosim::core::CheckpointError(
          f.path().string() + " has " + std::to_string(f.size()) +
          " bytes, the checkpoint recorded " + std::to_string(want) +
          ": rows of the run are missing, it cannot be continued");
    }
  };
  check(timeseries_, at.timeseries);
  check(iterations_, at.iterations);
  check(residuals_, at.residuals);
}

void ResultsWriter::cutToCheckpoint() {
  timeseries_.truncate(resumeAt_.timeseries);
  iterations_.truncate(resumeAt_.iterations);
  residuals_.truncate(resumeAt_.residuals);
}

ResultsWriter::Positions ResultsWriter::positions() const {
  return Positions{timeseries_.size(), iterations_.size(), residuals_.size()};
}

void ResultsWriter::sync() {
  timeseries_.sync();
  iterations_.sync();
  residuals_.sync();
}

std::vector<std::string> ResultsWriter::stateColumns(const std::vector<std::string>& bodies) {
  std::vector<std::string> out = {"step", "time_s", "iterations", "converged"};
  for (const auto& b : bodies) {
    for (const char* c : kKinematicsColumns) out.push_back(b + "_" + c);
    for (const char* c : kLoadColumns) out.push_back(b + "_" + c);
  }
  return out;
}

void ResultsWriter::writeCase(const std::string& yamlText) {
  writeWholeFile(directory_ / "case.yaml", yamlText);
}

void ResultsWriter::setChannels(std::vector<core::ChannelColumn> channels) {
  if (headersWritten_) throw std::logic_error("ResultsWriter: channels set after the first row");
  channels_ = std::move(channels);
}

void ResultsWriter::writeHeaders() {
  std::string columns = "column,unit,source\n";
  std::string header = "step,time_s,iterations,converged";
  columns += "step,-,coupler\ntime_s,s,coupler\niterations,-,coupler\nconverged,-,coupler\n";
  for (const auto& b : bodies_) {
    for (std::size_t i = 0; i < kKinematicsColumns.size(); ++i) {
      header += ',' + b + '_' + kKinematicsColumns[i];
      columns += b + '_' + kKinematicsColumns[i] + ',' + kKinematicsUnits[i] + ",kinematics\n";
    }
    for (std::size_t i = 0; i < kLoadColumns.size(); ++i) {
      header += ',' + b + '_' + kLoadColumns[i];
      columns += b + '_' + kLoadColumns[i] + ',' + kLoadUnits[i] + ",loads\n";
    }
  }
  for (const auto& c : channels_) {
    header += ',' + c.name;
    columns += c.name + ',' + c.unit + ',' + c.node + '\n';
  }
  header += '\n';
  writeWholeFile(directory_ / "columns.csv", columns);
  timeseries_.append(header);
  headersWritten_ = true;
}

void ResultsWriter::writeState(long step, double time_s, unsigned iterations, bool converged,
                               const railcosim::core::KinematicsSet& kinematics,
                               const railcosim::core::LoadSet& loads,
                               const std::vector<double>& channels) {
  if (!headersWritten_) writeHeaders();
  if (kinematics.size() != bodies_.size() || loads.size() != bodies_.size() ||
      channels.size() != channels_.size()) {
    throw std::logic_error("ResultsWriter: row does not match the declared columns");
  }
  std::string row = std::to_string(step);
  put(row, time_s);
  row += ',' + std::to_string(iterations) + (converged ? ",1" : ",0");
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    for (int i = 0; i < 6; ++i) put(row, kinematics[b].pos[i]);
    for (int i = 0; i < 6; ++i) put(row, kinematics[b].vel[i]);
    for (int i = 0; i < 6; ++i) put(row, kinematics[b].acc[i]);
    for (int i = 0; i < 3; ++i) put(row, loads[b].force[i]);
    for (int i = 0; i < 3; ++i) put(row, loads[b].moment[i]);
  }
  for (double v : channels) put(row, v);
  row += '\n';
  timeseries_.append(row);
}

void ResultsWriter::writeIterations(const core::StepReport& r) {
  const core::IterationRecord last = r.records.empty() ? core::IterationRecord{} : r.records.back();
  std::string row = std::to_string(r.step);
  put(row, r.time_s);
  row += ',' + std::to_string(r.iterations) + (r.converged ? ",1" : ",0");
  put(row, last.kinematics.relative);
  put(row, last.kinematics.absolute);
  put(row, last.loads.relative);
  put(row, last.loads.absolute);
  put(row, last.omega);
  row += ',' + std::to_string(last.columns);
  put(row, r.wallFluid_s);
  put(row, r.wallDynamics_s);
  put(row, r.wallCoupler_s);
  put(row, r.wallStep_s);
  row += '\n';
  iterations_.append(row);

  std::string rows;
  for (const auto& rec : r.records) {
    rows += std::to_string(r.step) + ',' + std::to_string(rec.iteration);
    put(rows, rec.kinematics.relative);
    put(rows, rec.kinematics.absolute);
    put(rows, rec.loads.relative);
    put(rows, rec.loads.absolute);
    put(rows, rec.omega);
    rows += ',' + std::to_string(rec.columns);
    put(rows, rec.wallFluid_s);
    put(rows, rec.wallDynamics_s);
    rows += '\n';
  }
  if (!rows.empty()) residuals_.append(rows);
}

void ResultsWriter::writeRunJson(const std::string& json) {
  core::writeAtomically(directory_ / "run.json", json + "\n");
}

void ResultsWriter::close() {
  timeseries_.close();
  iterations_.close();
  residuals_.close();
}

void ResultsWriter::writeFinalRunJson(const std::string& json) {
  reserve_.release();
  writeRunJson(json);
}

}  // namespace railcosim::coupler::output
