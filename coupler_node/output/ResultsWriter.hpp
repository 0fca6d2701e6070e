#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/core/BodySets.hpp"
#include "coupler_node/core/ChannelColumn.hpp"
#include "coupler_node/core/CheckedAppendFile.hpp"
#include "coupler_node/core/ResultsPositions.hpp"
#include "coupler_node/core/SpaceReserve.hpp"
#include "coupler_node/core/StepReport.hpp"

namespace railcosim::coupler::output {

/// The results folder of a run: timeseries.csv (accepted kinematics and loads of every body and
/// every channel per step; step -1 is the initial state), iterations.csv (per step), residuals.csv
/// (per sub-iteration), columns.csv (unit of every timeseries column), case.yaml and run.json.
/// Every row is handed to the OS (one write) when written, so an aborted run keeps all accepted
/// steps. Every write is checked: a failure throws ResultsWriteError (file and OS error) and
/// leaves each CSV file ending at its last complete row. A hidden space reserve (kReserveFile) is
/// held from the constructor to writeFinalRunJson(), which frees it first, so that the final
/// run.json fits even on a full disk. Call sequence: constructor, writeCase(), writeRunJson()...,
/// setChannels(), writeState()/writeIterations() per step, close() (a run that wrote all its
/// rows), writeFinalRunJson().
class ResultsWriter {
 public:
  static constexpr const char* kReserveFile = ".run.json.reserve";
  static constexpr std::uint64_t kReserveBytes = 32 * 1024;

  ResultsWriter(const std::filesystem::path& directory, std::vector<std::string> bodies);
  /// Where each CSV file ended at a checkpoint (bytes).
  using Positions = core::ResultsPositions;
  /// A restart: continues the results folder of an earlier run. Checks that every CSV file holds
  /// at least the rows of the checkpoint (CheckpointError otherwise), changes nothing yet;
  /// cutToCheckpoint() then drops the rows written after it.
  ResultsWriter(const std::filesystem::path& directory, std::vector<std::string> bodies,
                std::vector<core::ChannelColumn> channels, const Positions& at);
  /// Restart: cuts the CSV files back to the checkpoint's positions (once the nodes restored).
  void cutToCheckpoint();
  Positions positions() const;
  /// fsync() of the CSV files, before a checkpoint records their positions.
  void sync();
  const std::vector<core::ChannelColumn>& channels() const { return channels_; }

  /// Names of the coupler's own timeseries columns (step, time, kinematics and loads per body).
  static std::vector<std::string> stateColumns(const std::vector<std::string>& bodies);

  void writeCase(const std::string& yamlText);
  /// Declares the channel columns; must be called before the first writeState().
  void setChannels(std::vector<core::ChannelColumn> channels);
  void writeState(long step, double time_s, unsigned iterations, bool converged,
                  const railcosim::core::KinematicsSet& kinematics,
                  const railcosim::core::LoadSet& loads, const std::vector<double>& channels);
  /// One row of iterations.csv and the step's rows of residuals.csv (one write each).
  void writeIterations(const core::StepReport& report);
  /// Writes run.json atomically (temporary file, fsync, rename): always valid JSON.
  void writeRunJson(const std::string& json);
  /// Syncs and closes the CSV files, checked.
  void close();
  /// Frees the space reserve, then writes run.json atomically: the last write of a run.
  void writeFinalRunJson(const std::string& json);
  const std::filesystem::path& directory() const { return directory_; }

 private:
  void writeHeaders();

  std::filesystem::path directory_;
  std::vector<std::string> bodies_;
  std::vector<core::ChannelColumn> channels_;
  core::SpaceReserve reserve_;  // before the files: allocated first
  core::CheckedAppendFile timeseries_;
  core::CheckedAppendFile iterations_;
  core::CheckedAppendFile residuals_;
  bool headersWritten_ = false;
  Positions resumeAt_;
};

}  // namespace railcosim::coupler::output
