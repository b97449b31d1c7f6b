#include "scenarios/observers/recording/csv_writer.h"

#include <algorithm>
#include <charconv>
#include <iostream>
#include <stdexcept>

namespace forcesim::scenarios::recording {
namespace {

// Fields per block handed to the writer thread: about 100 rows of the widest streams.
constexpr size_t kBlockFields = 1 << 14;
// The longest text of a double, shortest round trip or rounded to at most 17 significant digits:
// "-2.2250738585072014e-308".
constexpr size_t kMaxNumberChars = 24;

}  // namespace

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns, int significant_digits)
    : path_(path), columns_(columns.size()), significant_digits_(significant_digits) {
  for (const std::string& c : columns)
    if (c.find(',') != std::string::npos) throw std::logic_error("CSV column with a comma: " + c);
  if (significant_digits_ > 17) throw std::logic_error(path + ": more than 17 significant digits asked");
  // the buffers before the file, so that nothing but the thread can fail with the file open
  for (Block* b : {&filling_, &writing_}) b->numbers.reserve(kBlockFields + columns.size());
  text_.resize((kMaxNumberChars + 1) * (kBlockFields + columns.size()));
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error(path + ": file: cannot be created");
  for (size_t i = 0; i < columns.size(); ++i) {
    std::fputs(columns[i].c_str(), file_);
    std::fputc(i + 1 < columns.size() ? ',' : '\n', file_);
  }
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
  filling_.numbers.push_back(value);
  ++filling_.fields;
  ++fields_;
  return *this;
}

CsvWriter& CsvWriter::Add(const std::string& text) {
  if (closed_) throw std::logic_error(path_ + ": a field added after Close()");
  filling_.text_fields.push_back(filling_.fields);
  filling_.texts.push_back(text);
  filling_.text_chars += text.size();
  ++filling_.fields;
  ++fields_;
  return *this;
}

void CsvWriter::EndRow() {
  if (fields_ != columns_)
    throw std::logic_error(path_ + ": row with " + std::to_string(fields_) + " fields, expected " +
                           std::to_string(columns_));
  fields_ = 0;
  ++rows_;
  if (filling_.fields >= kBlockFields) HandOver();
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
  // every field but a text fits kMaxNumberChars, and is followed by a ',' or a '\n'
  const size_t most = (kMaxNumberChars + 1) * block.fields + block.text_chars;
  if (text_.size() < most) text_.resize(most);
  // locals, not members, in the loop: the stores through `out` (a char*) could alias any member,
  // and the compiler would load them again at every field
  const size_t fields = block.fields, columns = columns_, texts = block.text_fields.size();
  const int digits = significant_digits_;
  const double* number = block.numbers.data();
  const size_t* text_field = block.text_fields.data();
  const std::string* text = block.texts.data();
  char* const begin = text_.data();
  char* out = begin;
  size_t text_index = 0, column = 0;
  for (size_t field = 0; field < fields; ++field) {
    if (text_index < texts && text_field[text_index] == field) {
      const std::string& t = text[text_index++];
      out = std::copy(t.begin(), t.end(), out);
    } else {
      const double value = *number++;
      out = (digits > 0 ? std::to_chars(out, out + kMaxNumberChars, value, std::chars_format::general, digits)
                        : std::to_chars(out, out + kMaxNumberChars, value))
                .ptr;
    }
    if (++column == columns) {
      *out++ = '\n';
      column = 0;
    } else if (field + 1 < fields) {
      *out++ = ',';
    }
  }
  fwrite_unlocked(begin, 1, static_cast<size_t>(out - begin), file_);  // only this thread writes rows
}

void CsvWriter::Close() {
  if (closed_) return;
  closed_ = true;
  if (filling_.fields > 0) HandOver();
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

}  // namespace forcesim::scenarios::recording