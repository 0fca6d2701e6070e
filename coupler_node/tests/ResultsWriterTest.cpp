// ResultsWriter when the results folder runs out of room: a file-size limit (RLIMIT_FSIZE)
// stops timeseries.csv mid-run; the error names the file, every CSV file ends at a complete row
// and the final run.json is still written (the space reserve). Then the files of a run
// (docs/results.md): the headers and units, the text of the iterations and residuals rows, the
// misuse it refuses, and the restart that continues a results folder from a checkpoint.
#include "coupler_node/output/ResultsWriter.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/core/CheckpointError.hpp"
#include "coupler_node/core/ResultsWriteError.hpp"
#include "tests/support/FileSizeLimit.hpp"
#include "tests/support/ProcessRunner.hpp"

namespace railcosim::coupler::output {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::size_t fields(const std::string& line) {
  return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

/// Every line of a CSV file is complete: same field count as the header, newline-terminated.
/// Returns the number of data rows.
std::size_t expectCompleteRows(const fs::path& p) {
  const std::string text = readAll(p);
  EXPECT_FALSE(text.empty()) << p;
  if (text.empty()) return 0;
  EXPECT_EQ(text.back(), '\n') << p << " does not end at a row boundary";
  std::istringstream in(text);
  std::string header;
  std::getline(in, header);
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    EXPECT_EQ(fields(line), fields(header)) << p << " row " << rows;
  }
  return rows;
}

class ResultsWriterFailure : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::freshDir("results"); }
  void TearDown() override { fs::remove_all(dir_); }

  /// A step whose numbers have long texts (about 20 characters each).
  static core::StepReport step(unsigned n) {
    core::StepReport r;
    r.step = n;
    r.time_s = 0.001 * (n + 1) + 1e-13;
    r.iterations = 3;
    r.converged = true;
    r.kinematics.resize(2);
    r.loads.resize(2);
    for (auto& k : r.kinematics) k.pos.setConstant(0.1234567890123 + n);
    for (auto& l : r.loads) l.force.setConstant(-98765.43210987 * n);
    for (unsigned i = 0; i < 3; ++i) {
      core::IterationRecord rec;
      rec.iteration = i;
      rec.kinematics.relative = 1.0 / 3.0;
      r.records.push_back(rec);
    }
    return r;
  }

  fs::path dir_;
};

TEST_F(ResultsWriterFailure, AFullTimeseriesStopsAtARowBoundaryAndTheFinalRunJsonIsWritten) {
  ResultsWriter w(dir_, {"car1", "car2"});
  w.writeCase("run:\n  dt_s: 0.001\n");
  w.writeRunJson("{\"status\": \"running\"}");
  w.setChannels({core::ChannelColumn{"p1_pa", "Pa", "fluid"}});
  EXPECT_TRUE(fs::exists(dir_ / ResultsWriter::kReserveFile));
  std::string message;
  fs::path failed;
  unsigned written = 0;
  {
    // 16 KiB per file: the timeseries rows (about 1 KiB) reach it long before the others.
    testing::FileSizeLimit limit(16 * 1024);
    try {
      for (; written < 1000; ++written) {
        const core::StepReport r = step(written);
        w.writeState(written, r.time_s, r.iterations, r.converged, r.kinematics, r.loads, {1e5});
        w.writeIterations(r);
      }
    } catch (const core::ResultsWriteError& e) {
      message = e.what();
      failed = e.file();
    }
    ASSERT_FALSE(message.empty()) << "nothing failed under a 16 KiB file-size limit";
    // The reserve is freed for the final run.json, which names the failure.
    w.writeFinalRunJson("{\"status\": \"failed\", \"error\": \"" + message + "\"}");
  }
  EXPECT_EQ(failed, dir_ / "timeseries.csv");
  EXPECT_NE(message.find((dir_ / "timeseries.csv").string()), std::string::npos) << message;
  EXPECT_NE(message.find(std::strerror(EFBIG)), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir_ / ResultsWriter::kReserveFile));
  EXPECT_EQ(readAll(dir_ / "run.json"),
            "{\"status\": \"failed\", \"error\": \"" + message + "\"}\n");
  EXPECT_FALSE(fs::exists(dir_ / ".run.json.tmp"));

  EXPECT_LE(fs::file_size(dir_ / "timeseries.csv"), 16u * 1024u);
  EXPECT_EQ(expectCompleteRows(dir_ / "timeseries.csv"), written);
  EXPECT_EQ(expectCompleteRows(dir_ / "iterations.csv"), written);
  EXPECT_EQ(expectCompleteRows(dir_ / "residuals.csv"), 3 * written);
  EXPECT_GT(written, 5u);
}

TEST_F(ResultsWriterFailure, ACompleteRunLeavesNoReserveAndTheSameRowsAsBefore) {
  {
    ResultsWriter w(dir_, {"car1"});
    w.writeCase("x: 1\n");
    w.writeRunJson("{}");
    EXPECT_EQ(fs::file_size(dir_ / ResultsWriter::kReserveFile), ResultsWriter::kReserveBytes);
    w.setChannels({});
    railcosim::core::KinematicsSet k(1);
    railcosim::core::LoadSet l(1);
    k[0].pos[2] = 0.1;
    l[0].force[2] = -2.5e4;
    w.writeState(-1, 0.0, 0, true, k, l, {});
    w.writeState(0, 0.002, 4, false, k, l, {});
    w.close();
    w.writeFinalRunJson("{\"status\": \"finished\"}");
  }
  EXPECT_FALSE(fs::exists(dir_ / ResultsWriter::kReserveFile));
  EXPECT_EQ(readAll(dir_ / "case.yaml"), "x: 1\n");
  EXPECT_EQ(readAll(dir_ / "run.json"), "{\"status\": \"finished\"}\n");
  const std::string ts = readAll(dir_ / "timeseries.csv");
  // Same text as the stream-based writer gave: shortest round-trip numbers, 0/1 for converged.
  const std::string body =
      ",0,0,0.1,0,0,0" + std::string(",0,0,0,0,0,0,0,0,0,0,0,0") + ",0,0,-25000,0,0,0\n";
  EXPECT_EQ(ts.substr(ts.find('\n') + 1), "-1,0,0,1" + body + "0,0.002,4,0" + body);
  EXPECT_EQ(expectCompleteRows(dir_ / "columns.csv"), 4u + 24u);
}

TEST_F(ResultsWriterFailure, AResultsFolderThatCannotBeCreatedIsNamed) {
  const fs::path blocked = dir_ / "file";
  std::ofstream(blocked) << "not a folder";
  try {
    ResultsWriter w(blocked / "out", {"car1"});
    FAIL() << "a results folder below a file was created";
  } catch (const core::ResultsWriteError& e) {
    EXPECT_NE(std::string(e.what()).find((blocked / "out").string()), std::string::npos)
        << e.what();
  }
}

/// The data rows of a CSV file (its header dropped).
std::string rowsOf(const fs::path& p) {
  const std::string text = readAll(p);
  return text.substr(text.find('\n') + 1);
}

std::string firstLine(const fs::path& p) {
  const std::string text = readAll(p);
  return text.substr(0, text.find('\n'));
}

/// A step with two sub-iterations whose numbers are short and exact in decimal.
core::StepReport twoIterationStep() {
  core::StepReport r;
  r.step = 7;
  r.time_s = 0.008;
  r.iterations = 2;
  r.converged = true;
  for (unsigned i = 0; i < 2; ++i) {
    core::IterationRecord rec;
    rec.iteration = i;
    rec.kinematics = core::ResidualNorms{0.5 / (i + 1), 0.25 / (i + 1), false};
    rec.loads = core::ResidualNorms{0.125, 8.0 * (i + 1), false};
    rec.omega = 0.5;
    rec.columns = static_cast<int>(i);
    rec.wallFluid_s = 0.75;
    rec.wallDynamics_s = 1.5;
    r.records.push_back(rec);
  }
  r.wallFluid_s = 1.5;
  r.wallDynamics_s = 3;
  r.wallCoupler_s = 0.0625;
  r.wallStep_s = 4.5625;
  return r;
}

using ResultsWriterFiles = ResultsWriterFailure;

TEST_F(ResultsWriterFiles, HeadersNameEveryColumnAndColumnsCsvGivesItsUnitAndSource) {
  ResultsWriter w(dir_, {"head"});
  w.setChannels({core::ChannelColumn{"p_tail_pa", "Pa", "fluid"}});
  railcosim::core::KinematicsSet k(1);
  railcosim::core::LoadSet l(1);
  w.writeState(-1, 0.0, 0, true, k, l, {101325.0});
  w.close();
  std::string header = "step,time_s,iterations,converged";
  for (const auto& c : ResultsWriter::stateColumns({"head"})) {
    if (c.rfind("head_", 0) == 0) header += "," + c;
  }
  EXPECT_EQ(firstLine(dir_ / "timeseries.csv"), header + ",p_tail_pa");
  EXPECT_EQ(firstLine(dir_ / "iterations.csv"),
            "step,time_s,iterations,converged,kinematics_rel,kinematics_abs,loads_rel,"
            "loads_abs,omega,qn_columns,wall_fluid_s,wall_dynamics_s,wall_coupler_s,"
            "wall_step_s");
  EXPECT_EQ(firstLine(dir_ / "residuals.csv"),
            "step,iteration,kinematics_rel,kinematics_abs,loads_rel,loads_abs,omega,"
            "qn_columns,wall_fluid_s,wall_dynamics_s");
  const std::string columns = readAll(dir_ / "columns.csv");
  EXPECT_EQ(columns.rfind("column,unit,source\nstep,-,coupler\ntime_s,s,coupler\n", 0), 0u);
  for (const char* line : {"head_x_m,m,kinematics\n", "head_vroll_rad_s,rad/s,kinematics\n",
                           "head_az_m_s2,m/s^2,kinematics\n", "head_fx_n,N,loads\n",
                           "head_mz_nm,N*m,loads\n", "p_tail_pa,Pa,fluid\n"}) {
    EXPECT_NE(columns.find(line), std::string::npos) << line;
  }
  EXPECT_EQ(expectCompleteRows(dir_ / "columns.csv"), 4u + 24u + 1u);
  std::string zeros;
  for (int i = 0; i < 24; ++i) zeros += ",0";
  EXPECT_EQ(rowsOf(dir_ / "timeseries.csv"), "-1,0,0,1" + zeros + ",101325\n");
}

TEST_F(ResultsWriterFiles, StateColumnsAreStepTimeIterationsConvergedThen24PerBody) {
  const auto c = ResultsWriter::stateColumns({"head", "tail"});
  ASSERT_EQ(c.size(), 4u + 2u * 24u);
  EXPECT_EQ(c[0], "step");
  EXPECT_EQ(c[3], "converged");
  EXPECT_EQ(c[4], "head_x_m");
  EXPECT_EQ(c[4 + 17], "head_ayaw_rad_s2");
  EXPECT_EQ(c[4 + 18], "head_fx_n");
  EXPECT_EQ(c[4 + 23], "head_mz_nm");
  EXPECT_EQ(c[4 + 24], "tail_x_m");
}

TEST_F(ResultsWriterFiles, IterationsHoldTheLastSubIterationResidualsHoldEveryOne) {
  ResultsWriter w(dir_, {"head"});
  w.writeIterations(twoIterationStep());
  w.close();
  // Shortest round-trip texts of the numbers: 0.5 / 2 = 0.25, 0.25 / 2 = 0.125.
  EXPECT_EQ(rowsOf(dir_ / "iterations.csv"),
            "7,0.008,2,1,0.25,0.125,0.125,16,0.5,1,1.5,3,0.0625,4.5625\n");
  EXPECT_EQ(rowsOf(dir_ / "residuals.csv"),
            "7,0,0.5,0.25,0.125,8,0.5,0,0.75,1.5\n"
            "7,1,0.25,0.125,0.125,16,0.5,1,0.75,1.5\n");
}

TEST_F(ResultsWriterFiles, AStepWithoutSubIterationsWritesZerosAndNoResidualRows) {
  ResultsWriter w(dir_, {"head"});
  core::StepReport r;
  r.step = 0;
  r.time_s = 0.001;
  r.iterations = 1;
  r.converged = false;
  w.writeIterations(r);
  w.close();
  EXPECT_EQ(rowsOf(dir_ / "iterations.csv"), "0,0.001,1,0,0,0,0,0,0,0,0,0,0,0\n");
  EXPECT_EQ(rowsOf(dir_ / "residuals.csv"), "");
}

TEST_F(ResultsWriterFiles, ChannelsAfterTheFirstRowAndRowsOfTheWrongShapeAreRefused) {
  ResultsWriter w(dir_, {"head"});
  w.setChannels({core::ChannelColumn{"p_pa", "Pa", "fluid"}});
  railcosim::core::KinematicsSet k(1);
  railcosim::core::LoadSet l(1);
  EXPECT_THROW(w.writeState(0, 0.001, 1, true, k, l, {}), std::logic_error);  // 1 channel declared
  EXPECT_THROW(w.writeState(0, 0.001, 1, true, railcosim::core::KinematicsSet(2), l, {1.0}),
               std::logic_error);
  EXPECT_THROW(w.writeState(0, 0.001, 1, true, k, railcosim::core::LoadSet(0), {1.0}),
               std::logic_error);
  w.writeState(0, 0.001, 1, true, k, l, {1.0});
  EXPECT_THROW(w.setChannels({}), std::logic_error);
  EXPECT_EQ(expectCompleteRows(dir_ / "timeseries.csv"), 1u);
}

TEST_F(ResultsWriterFiles, ARestartCutsEveryFileBackToTheCheckpointAndAppendsAfterIt) {
  railcosim::core::KinematicsSet k(1);
  railcosim::core::LoadSet l(1);
  const std::vector<core::ChannelColumn> channels = {core::ChannelColumn{"p_pa", "Pa", "fluid"}};
  ResultsWriter::Positions at;
  std::string timeseriesAtCheckpoint, residualsAtCheckpoint;
  {
    ResultsWriter w(dir_, {"head"});
    w.setChannels(channels);
    w.writeState(-1, 0.0, 0, true, k, l, {0.0});
    w.writeState(0, 0.001, 2, true, k, l, {1.0});
    w.writeIterations(twoIterationStep());
    w.sync();
    at = w.positions();
    timeseriesAtCheckpoint = readAll(dir_ / "timeseries.csv");
    residualsAtCheckpoint = readAll(dir_ / "residuals.csv");
    EXPECT_EQ(at.timeseries, timeseriesAtCheckpoint.size());
    EXPECT_EQ(at.residuals, residualsAtCheckpoint.size());
    // Rows after the checkpoint, lost with the run that was killed.
    w.writeState(1, 0.002, 3, false, k, l, {2.0});
    w.writeIterations(twoIterationStep());
  }
  ResultsWriter r(dir_, {"head"}, channels, at);
  EXPECT_EQ(r.channels().size(), 1u);
  // Nothing changes until the nodes have restored their checkpoint.
  EXPECT_GT(fs::file_size(dir_ / "timeseries.csv"), at.timeseries);
  r.cutToCheckpoint();
  EXPECT_EQ(readAll(dir_ / "timeseries.csv"), timeseriesAtCheckpoint);
  EXPECT_EQ(readAll(dir_ / "residuals.csv"), residualsAtCheckpoint);
  EXPECT_EQ(fs::file_size(dir_ / "iterations.csv"), at.iterations);
  EXPECT_EQ(r.positions().timeseries, at.timeseries);
  // The continued run appends after the checkpoint, without a second header.
  r.writeState(1, 0.002, 3, false, k, l, {2.5});
  r.close();
  EXPECT_EQ(readAll(dir_ / "timeseries.csv")
                .substr(timeseriesAtCheckpoint.size())
                .rfind("1,0.002,3,0,", 0),
            0u);
  EXPECT_EQ(expectCompleteRows(dir_ / "timeseries.csv"), 3u);
}

TEST_F(ResultsWriterFiles, ARestartFromAFolderWithFewerBytesThanTheCheckpointIsRefused) {
  {
    ResultsWriter w(dir_, {"head"});
    w.close();
  }
  ResultsWriter::Positions at;
  at.timeseries = 0;
  at.iterations = fs::file_size(dir_ / "iterations.csv") + 1;  // one byte more than there is
  at.residuals = 0;
  try {
    ResultsWriter r(dir_, {"head"}, {}, at);
    FAIL() << "a folder shorter than its checkpoint was continued";
  } catch (const railcosim::core::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "iterations.csv").string() + " has "),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("it cannot be continued"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace railcosim::coupler::output
