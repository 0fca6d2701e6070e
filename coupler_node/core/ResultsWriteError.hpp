#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace railcosim::coupler::core {

/// A file of the results folder could not be written (full disk, file-size limit, I/O error).
/// The message is one line naming the file and the OS error; the coupler ends the run with
/// ABORT, run.json state "failed" and exit code 74 (docs/protocol.md §6).
class ResultsWriteError : public std::runtime_error {
 public:
  /// `errnum` is the errno of the failed call; `detail` is appended to the message as is.
  ResultsWriteError(const std::filesystem::path& file, int errnum, const std::string& detail = "")
      : std::runtime_error("cannot write " + file.string() + ": " +
                           std::system_category().message(errnum) + detail),
        file_(file),
        errnum_(errnum) {}

  const std::filesystem::path& file() const { return file_; }
  int errnum() const { return errnum_; }

 private:
  std::filesystem::path file_;
  int errnum_;
};

}  // namespace railcosim::coupler::core
