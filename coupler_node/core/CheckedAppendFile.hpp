#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace railcosim::coupler::core {

/// A file that grows by whole records only, with every write checked (POSIX file descriptor,
/// O_APPEND). append() writes a record completely or not at all: on a failed or short write the
/// file is cut back (ftruncate) to the end of the last complete record and ResultsWriteError is
/// thrown naming the file and the OS error. Nothing is buffered in the process, so a record is
/// in the file (page cache) when append() returns; close() also fsyncs and checks both.
/// Call sequence: constructor (creates or empties the file), append()..., close().
class CheckedAppendFile {
 public:
  explicit CheckedAppendFile(std::filesystem::path path);
  /// Opens an existing file to append to it (a restart), keeping its content.
  static CheckedAppendFile openExisting(std::filesystem::path path);
  ~CheckedAppendFile();
  CheckedAppendFile(CheckedAppendFile&& other) noexcept;
  CheckedAppendFile& operator=(CheckedAppendFile&& other) noexcept;
  CheckedAppendFile(const CheckedAppendFile&) = delete;
  CheckedAppendFile& operator=(const CheckedAppendFile&) = delete;

  /// Appends one or more complete records (e.g. CSV rows ending in '\n'), all or nothing.
  void append(std::string_view records);
  /// fsync(): the records are on the device.
  void sync();
  /// sync() and close(), both checked; the file can no longer be appended to.
  void close();
  /// Cuts the file back to `size` bytes (a restart drops the rows after its checkpoint).
  void truncate(std::uint64_t size);

  const std::filesystem::path& path() const { return path_; }
  /// Bytes of complete records in the file.
  std::uint64_t size() const { return size_; }

 private:
  CheckedAppendFile(std::filesystem::path path, int fd, std::uint64_t size)
      : path_(std::move(path)), fd_(fd), size_(size) {}

  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

}  // namespace railcosim::coupler::core
