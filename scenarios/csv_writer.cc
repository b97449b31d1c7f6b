#include "scenarios/csv_writer.h"

#include <charconv>
#include <stdexcept>

namespace forcesim::scenarios {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), columns_(columns.size()), buffer_(64) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error(path + ": file: cannot be created");
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].find(',') != std::string::npos) throw std::logic_error("CSV column with a comma: " + columns[i]);
    std::fputs(columns[i].c_str(), file_);
    std::fputc(i + 1 < columns.size() ? ',' : '\n', file_);
  }
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::Separator() {
  if (fields_ > 0) putc_unlocked(',', file_);  // one writer per file: stdio's locking is not needed
  ++fields_;
}

CsvWriter& CsvWriter::Add(double value) {
  Separator();
  const auto result = std::to_chars(buffer_.data(), buffer_.data() + buffer_.size(), value);
  fwrite_unlocked(buffer_.data(), 1, result.ptr - buffer_.data(), file_);
  return *this;
}

CsvWriter& CsvWriter::Add(const std::string& text) {
  Separator();
  std::fputs(text.c_str(), file_);
  return *this;
}

void CsvWriter::EndRow() {
  if (fields_ != columns_)
    throw std::logic_error(path_ + ": row with " + std::to_string(fields_) + " fields, expected " + std::to_string(columns_));
  putc_unlocked('\n', file_);
  fields_ = 0;
  ++rows_;
}

}  // namespace forcesim::scenarios
