#include "common/core/StateWriter.hpp"

#include "common/core/Checksum.hpp"
#include "common/core/StateRecordType.hpp"

namespace railcosim::core {

StateWriter::StateWriter(std::string_view tag, std::uint64_t step) {
  content_.append(kStateMagic, sizeof(kStateMagic) - 1);
  const std::uint32_t version = kFormatVersion;
  raw(&version, sizeof version);
  rawU64(tag.size());
  content_.append(tag);
  rawU64(step);
}

void StateWriter::raw(const void* data, std::size_t size) {
  content_.append(static_cast<const char*>(data), size);
}

void StateWriter::beginRecord(std::uint8_t type, std::string_view name) {
  raw(&type, 1);
  rawU64(name.size());
  content_.append(name);
}

void StateWriter::put(std::string_view name, double value) {
  beginRecord(static_cast<std::uint8_t>(StateRecordType::Number), name);
  raw(&value, sizeof value);
}

void StateWriter::putInteger(std::string_view name, std::int64_t value) {
  beginRecord(static_cast<std::uint8_t>(StateRecordType::Integer), name);
  raw(&value, sizeof value);
}

void StateWriter::put(std::string_view name, const std::vector<double>& values) {
  beginRecord(static_cast<std::uint8_t>(StateRecordType::Numbers), name);
  rawU64(values.size());
  if (!values.empty()) raw(values.data(), values.size() * sizeof(double));
}

void StateWriter::put(std::string_view name, const Eigen::VectorXd& values) {
  beginRecord(static_cast<std::uint8_t>(StateRecordType::Numbers), name);
  rawU64(static_cast<std::uint64_t>(values.size()));
  if (values.size() > 0)
    raw(values.data(), static_cast<std::size_t>(values.size()) * sizeof(double));
}

void StateWriter::put(std::string_view name, const Eigen::MatrixXd& values) {
  beginRecord(static_cast<std::uint8_t>(StateRecordType::Matrix), name);
  rawU64(static_cast<std::uint64_t>(values.rows()));
  rawU64(static_cast<std::uint64_t>(values.cols()));
  if (values.size() > 0)
    raw(values.data(), static_cast<std::size_t>(values.size()) * sizeof(double));
}

void StateWriter::putText(std::string_view name, std::string_view text) {
  beginRecord(static_cast<std::uint8_t>(StateRecordType::Text), name);
  rawU64(text.size());
  content_.append(text);
}

std::string StateWriter::bytes() const {
  std::string out = content_;
  const std::uint64_t sum = checksum64(content_);
  out.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return out;
}

}  // namespace railcosim::core
