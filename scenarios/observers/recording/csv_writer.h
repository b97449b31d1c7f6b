// A plain CSV file: one header row naming quantity, unit and frame of each column, then
// rows of numbers written with the shortest text that reads back to the same double (or, for
// files only drawn, with a given number of significant digits).
//
// The caller's Add() and EndRow() only copy the fields into a block; a thread of the writer's
// own turns full blocks into text and writes them (two blocks: one filling, one being written),
// so that recording a run at 1 kHz costs the simulation thread a copy of its numbers, not their
// formatting. The file is complete once Close() (or the destructor) returns.
#pragma once

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scenarios/observers/recording/table_writer.h"

namespace forcesim::scenarios::recording {

// Significant digits of the files written only for the plots (a 1400-pixel-wide plot resolves
// about 3; 7 keeps the time to 10 us over 99 s).
constexpr int kPlotSignificantDigits = 7;

class CsvWriter : public TableWriter {
 public:
  // Throws std::runtime_error naming the path when the file cannot be created.
  // significant_digits: 0 writes each number exactly (the shortest round-trip text); n > 0 rounds
  // it to n significant digits (plot data: smaller files that gnuplot parses faster).
  CsvWriter(const std::string& path, const std::vector<std::string>& columns, int significant_digits = 0);
  // Closes the file if still open; a write error is printed on stderr (call Close() to see it).
  ~CsvWriter() override;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Fields after Close() are a std::logic_error.
  using TableWriter::Add;
  CsvWriter& Add(double value) override;
  CsvWriter& Add(const std::string& text) override;  // a label column (no commas allowed)
  // Ends the row; throws std::logic_error if it does not have one field per column.
  void EndRow() override;
  // Writes what is left and closes the file; throws std::runtime_error naming the path when a
  // write failed (e.g. a full disk). Later calls do nothing.
  void Close() override;

  const std::string& path() const { return path_; }
  size_t rows() const override { return rows_; }

 private:
  // Fields in order, row after row (a new row every columns_ fields): the numbers, and the texts
  // with the index of their field in the block (a label column is rare: most rows are numbers only).
  struct Block {
    std::vector<double> numbers;
    std::vector<std::string> texts;
    std::vector<size_t> text_fields;  // ascending
    size_t fields = 0;
    size_t text_chars = 0;
    void clear() {
      numbers.clear();
      texts.clear();
      text_fields.clear();
      fields = text_chars = 0;
    }
  };
  void HandOver();  // gives filling_ to the writer thread once it has written the previous block
  void WriterThread();
  void Write(const Block& block);

  // Set by the constructor, then only read (by both threads).
  std::string path_;
  std::FILE* file_ = nullptr;
  size_t columns_ = 0;
  int significant_digits_ = 0;

  // The caller's, on cache lines of their own: the writer thread reading its block beside them
  // would otherwise take the line away at every Add() (false sharing; it doubled the cost of Add).
  alignas(64) Block filling_;
  size_t fields_ = 0, rows_ = 0;
  bool closed_ = false;

  // Shared with the writer thread, under mutex_.
  alignas(64) std::mutex mutex_;
  std::condition_variable changed_;
  Block writing_;
  bool block_ready_ = false, stopping_ = false;
  bool write_failed_ = false;  // the writer thread's; read by Close() after joining it
  std::vector<char> text_;     // the writer thread's
  std::thread thread_;
};

}  // namespace forcesim::scenarios::recording