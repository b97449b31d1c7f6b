#include "scenarios/csv_writer.h"

#include <charconv>
#include <iostream>
#include <stdexcept>

namespace forcesim::scenarios {
namespace {

// Fields per block handed to the writer thread: about 100 rows of the widest streams.
constexpr size_t kBlockFields = 1 << 14;

}  // namespace

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns, int significant_digits)
    : path_(path), columns_(columns.size()), significant_digits_(significant_digits) {
  for (const std::string& c : columns)
    if (c.find(',') != std::string::npos) throw std::logic_error("CSV column with a comma: " + c);
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error(path + ": file: cannot be created");
  for (size_t i = 0; i < columns.size(); ++i) {
    std::fputs(columns[i].c_str(), file_);
    std::fputc(i + 1 < columns.size() ? ',' : '\n', file_);
  }
  for (Block* b : {&filling_, &writing_}) {
    b->kinds.reserve(kBlockFields + columns.size() + 1);
    b->numbers.reserve(kBlockFields + columns.size());
  }
  text_.reserve(32 * kBlockFields);
  try {
    thread_ = std::thread(&CsvWriter::WriterThread, this);
  } catch (...) {
    std::fclose(file_);
    throw;
  }
}

CsvWriter::~CsvWriter() {
  try {
    Close();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
  }
}

CsvWriter& CsvWriter::Add(double value) {
  if (closed_) throw std::logic_error(path_ + ": a field added after Close()");
  filling_.kinds.push_back('n');
  filling_.numbers.push_back(value);
  ++fields_;
  return *this;
}

CsvWriter& CsvWriter::Add(const std::string& text) {
  if (closed_) throw std::logic_error(path_ + ": a field added after Close()");
  filling_.kinds.push_back('t');
  filling_.texts.push_back(text);
  ++fields_;
  return *this;
}

void CsvWriter::EndRow() {
  if (fields_ != columns_)
    throw std::logic_error(path_ + ": row with " + std::to_string(fields_) + " fields, expected " + std::to_string(columns_));
  filling_.kinds.push_back('\n');
  fields_ = 0;
  ++rows_;
  if (filling_.kinds.size() >= kBlockFields) HandOver();
}

void CsvWriter::HandOver() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !block_ready_; });
  std::swap(filling_, writing_);  // the written block comes back cleared, its capacity kept
  block_ready_ = true;
  lock.unlock();
  changed_.notify_all();
}

void CsvWriter::WriterThread() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return block_ready_ || stopping_; });
    if (!block_ready_) return;  // stopping, everything written
    lock.unlock();
    try {
      Write(writing_);  // writing_ is this thread's while block_ready_
    } catch (...) {     // e.g. out of memory: reported by Close()
      write_failed_ = true;
    }
    writing_.clear();
    lock.lock();
    block_ready_ = false;
    changed_.notify_all();
  }
}

void CsvWriter::Write(const Block& block) {
  text_.clear();
  size_t number = 0, text = 0;
  bool first = true;
  char digits[32];
  for (char kind : block.kinds) {
    if (kind == '\n') {
      text_.push_back('\n');
      first = true;
      continue;
    }
    if (!first) text_.push_back(',');
    first = false;
    if (kind == 'n') {
      const double value = block.numbers[number++];
      const auto result = significant_digits_ > 0
                              ? std::to_chars(digits, digits + sizeof(digits), value, std::chars_format::general,
                                              significant_digits_)
                              : std::to_chars(digits, digits + sizeof(digits), value);
      text_.append(digits, result.ptr);
    } else {
      text_.append(block.texts[text++]);
    }
  }
  fwrite_unlocked(text_.data(), 1, text_.size(), file_);  // only this thread writes rows
}

void CsvWriter::Close() {
  if (closed_) return;
  closed_ = true;
  if (!filling_.kinds.empty()) HandOver();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
  const bool failed = std::ferror(file_) != 0 || write_failed_;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed || close_failed) throw std::runtime_error(path_ + ": file: writing failed (is the disk full?)");
}

}  // namespace forcesim::scenarios
