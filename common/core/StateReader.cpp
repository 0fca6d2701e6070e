#include "common/core/StateReader.hpp"

#include <cstring>

#include "common/core/CheckpointError.hpp"
#include "common/core/Checksum.hpp"
#include "common/core/StateRecordType.hpp"
#include "common/core/StateWriter.hpp"

namespace railcosim::core {
namespace {

const char* typeName(std::uint8_t t) {
  switch (static_cast<StateRecordType>(t)) {
    case StateRecordType::Number:
      return "number";
    case StateRecordType::Integer:
      return "integer";
    case StateRecordType::Numbers:
      return "vector";
    case StateRecordType::Matrix:
      return "matrix";
    case StateRecordType::Text:
      return "text";
  }
  return "unknown";
}

}  // namespace

StateReader::StateReader(std::string bytes, std::string source, std::string_view expectedTag,
                         std::uint64_t expectedStep)
    : bytes_(std::move(bytes)), source_(std::move(source)) {
  constexpr std::size_t magicSize = sizeof(kStateMagic) - 1;
  if (bytes_.size() < magicSize || std::memcmp(bytes_.data(), kStateMagic, magicSize) != 0) {
    fail("not a railcosim checkpoint file (no " + std::string(kStateMagic) + " header)");
  }
  if (bytes_.size() < magicSize + 4 + 8 + 8 + 8) {
    fail("truncated: " + std::to_string(bytes_.size()) + " bytes");
  }
  end_ = bytes_.size() - 8;
  std::memcpy(&checksum_, bytes_.data() + end_, 8);
  if (checksum64(std::string_view(bytes_.data(), end_)) != checksum_) {
    fail("checksum mismatch: the file is truncated or damaged (" + std::to_string(bytes_.size()) +
         " bytes)");
  }
  pos_ = magicSize;
  std::uint32_t version = 0;
  need(4, "format version");
  std::memcpy(&version, bytes_.data() + pos_, 4);
  pos_ += 4;
  if (version != StateWriter::kFormatVersion) {
    fail("format version " + std::to_string(version) + ", this build reads version " +
         std::to_string(StateWriter::kFormatVersion));
  }
  const std::uint64_t tagSize = u64("case tag");
  need(tagSize, "case tag");
  const std::string tag = bytes_.substr(pos_, tagSize);
  pos_ += tagSize;
  if (tag != expectedTag) {
    fail("written by a run of another case (case hash " + tag + ", this case " +
         std::string(expectedTag) + ")");
  }
  const std::uint64_t step = u64("step");
  if (step != expectedStep) {
    fail("holds step " + std::to_string(step) + ", step " + std::to_string(expectedStep) +
         " was asked for");
  }
}

void StateReader::fail(const std::string& what) const {
  throw CheckpointError("checkpoint " + source_ + ": " + what);
}

void StateReader::need(std::size_t n, std::string_view what) const {
  if (pos_ > end_ || end_ - pos_ < n) fail("ends inside " + std::string(what));
}

std::uint64_t StateReader::u64(std::string_view what) {
  need(8, what);
  std::uint64_t v = 0;
  std::memcpy(&v, bytes_.data() + pos_, 8);
  pos_ += 8;
  return v;
}

void StateReader::expectRecord(std::uint8_t type, std::string_view name) {
  if (pos_ >= end_) fail("no record '" + std::string(name) + "' (the file ends before it)");
  const auto got = static_cast<std::uint8_t>(bytes_[pos_]);
  ++pos_;
  const std::uint64_t nameSize = u64("a record name");
  need(nameSize, "a record name");
  const std::string gotName = bytes_.substr(pos_, nameSize);
  pos_ += nameSize;
  if (gotName != name || got != type) {
    fail("expected the " + std::string(typeName(type)) + " '" + std::string(name) +
         "', found the " + typeName(got) + " '" + gotName.substr(0, 64) +
         "' (saved by another model layout)");
  }
}

void StateReader::checkSize(std::string_view name, std::uint64_t got, long expected) const {
  if (expected >= 0 && got != static_cast<std::uint64_t>(expected)) {
    fail("'" + std::string(name) + "' has " + std::to_string(got) + " entries, the model has " +
         std::to_string(expected) + " (saved by another model layout)");
  }
}

double StateReader::number(std::string_view name) {
  expectRecord(static_cast<std::uint8_t>(StateRecordType::Number), name);
  need(8, name);
  double v = 0.0;
  std::memcpy(&v, bytes_.data() + pos_, 8);
  pos_ += 8;
  return v;
}

std::int64_t StateReader::integer(std::string_view name) {
  expectRecord(static_cast<std::uint8_t>(StateRecordType::Integer), name);
  need(8, name);
  std::int64_t v = 0;
  std::memcpy(&v, bytes_.data() + pos_, 8);
  pos_ += 8;
  return v;
}

std::vector<double> StateReader::numbers(std::string_view name, long expectedSize) {
  expectRecord(static_cast<std::uint8_t>(StateRecordType::Numbers), name);
  const std::uint64_t n = u64(name);
  checkSize(name, n, expectedSize);
  if (n > (end_ - pos_) / 8) fail("'" + std::string(name) + "' ends early");
  std::vector<double> v(n);
  if (n > 0) std::memcpy(v.data(), bytes_.data() + pos_, n * 8);
  pos_ += n * 8;
  return v;
}

Eigen::VectorXd StateReader::vector(std::string_view name, long expectedSize) {
  const std::vector<double> v = numbers(name, expectedSize);
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out[static_cast<Eigen::Index>(i)] = v[i];
  return out;
}

Eigen::MatrixXd StateReader::matrix(std::string_view name, long expectedRows, long expectedCols) {
  expectRecord(static_cast<std::uint8_t>(StateRecordType::Matrix), name);
  const std::uint64_t rows = u64(name);
  const std::uint64_t cols = u64(name);
  checkSize(name, rows, expectedRows);
  checkSize(name, cols, expectedCols);
  if (cols != 0 && rows > (end_ - pos_) / 8 / cols) fail("'" + std::string(name) + "' ends early");
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  if (m.size() > 0) std::memcpy(m.data(), bytes_.data() + pos_, rows * cols * 8);
  pos_ += rows * cols * 8;
  return m;
}

std::string StateReader::text(std::string_view name) {
  expectRecord(static_cast<std::uint8_t>(StateRecordType::Text), name);
  const std::uint64_t n = u64(name);
  need(n, name);
  std::string s = bytes_.substr(pos_, n);
  pos_ += n;
  return s;
}

void StateReader::finish() const {
  if (pos_ != end_) {
    fail(std::to_string(end_ - pos_) +
         " bytes of records left unread (saved by another model layout)");
  }
}

}  // namespace railcosim::core
