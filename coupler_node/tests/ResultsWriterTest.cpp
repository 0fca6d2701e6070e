// ResultsWriter when the results folder runs out of room: a file-size limit (RLIMIT_FSIZE)
// stops timeseries.csv mid-run; the error names the file, every CSV file ends at a complete row
// and the final run.json is still written (the space reserve).
#include "coupler_node/core/ResultsWriter.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "coupler_node/core/ResultsWriteError.hpp"
#include "support/FileSizeLimit.hpp"
#include "support/ProcessRunner.hpp"

namespace railcosim::coupler {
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
  static StepReport step(unsigned n) {
    StepReport r;
    r.step = n;
    r.time_s = 0.001 * (n + 1) + 1e-13;
    r.iterations = 3;
    r.converged = true;
    r.kinematics.resize(2);
    r.loads.resize(2);
    for (auto& k : r.kinematics) k.pos.setConstant(0.1234567890123 + n);
    for (auto& l : r.loads) l.force.setConstant(-98765.43210987 * n);
    for (unsigned i = 0; i < 3; ++i) {
      IterationRecord rec;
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
  w.setChannels({ChannelColumn{"p1_pa", "Pa", "fluid"}});
  EXPECT_TRUE(fs::exists(dir_ / ResultsWriter::kReserveFile));
  std::string message;
  fs::path failed;
  unsigned written = 0;
  {
    // 16 KiB per file: the timeseries rows (about 1 KiB) reach it long before the others.
    testing::FileSizeLimit limit(16 * 1024);
    try {
      for (; written < 1000; ++written) {
        const StepReport r = step(written);
        w.writeState(written, r.time_s, r.iterations, r.converged, r.kinematics, r.loads, {1e5});
        w.writeIterations(r);
      }
    } catch (const ResultsWriteError& e) {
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
    core::KinematicsSet k(1);
    core::LoadSet l(1);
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
  } catch (const ResultsWriteError& e) {
    EXPECT_NE(std::string(e.what()).find((blocked / "out").string()), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace railcosim::coupler
