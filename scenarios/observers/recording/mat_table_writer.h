// One table of a run written as channels of the run's MAT file (mat_channels.h): the rows are
// copied into per-channel blocks and each full block is appended to the channels' growing
// matrices (one HDF5 chunk each); every few blocks the file is flushed, so that it is readable up
// to there even if the process dies. It is complete once Close() returns.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/observers/recording/mat_channels.h"
#include "scenarios/observers/recording/mat_file.h"
#include "scenarios/observers/recording/table_writer.h"

namespace forcesim::scenarios::recording {

using ChannelPlanner =
    std::function<std::vector<MatChannel>(const std::vector<std::string>&, const std::vector<bool>&)>;

class MatTableWriter : public TableWriter {
 public:
  // The table's channels go under `parent` (a struct of `file`); columns[0] is "time [s]". The
  // channels are planned at the first row, when the label columns are known.
  MatTableWriter(std::shared_ptr<MatFile> file, MatFile::Node parent, std::vector<std::string> columns,
                 ChannelPlanner planner, int block_samples, int deflate_level);
  ~MatTableWriter() override;
  using TableWriter::Add;
  TableWriter& Add(double value) override;
  TableWriter& Add(const std::string& text) override;
  void EndRow() override;
  void Close() override;
  std::size_t rows() const override { return rows_; }

 private:
  void Plan();                                           // creates the channels from the first row
  void WriteBlock();                                     // appends the block to the file and flushes it
  [[noreturn]] void Fail(const std::string& why) const;  // a std::logic_error naming the file

  std::shared_ptr<MatFile> keep_;  // the file outlives its tables, whatever the order they go in
  MatFile& file_;
  MatFile::Node parent_;
  std::vector<std::string> columns_;
  ChannelPlanner planner_;
  int block_samples_, deflate_level_;

  bool planned_ = false, closed_ = false;
  std::vector<double> first_numbers_;     // the first row, until it is planned
  std::vector<std::string> first_texts_;  // per column, "" for a number
  std::vector<bool> first_is_text_;
  std::vector<MatChannel> channels_;
  std::vector<int> channel_of_column_;      // -1: time
  std::vector<std::vector<double>> block_;  // per channel: samples x elements, sized once
  struct Destination {                      // where a column's field of row r goes: first[r * stride]
    double* first;
    int stride;
    bool label;
  };
  std::vector<Destination> destination_;  // per column
  std::vector<double> time_block_;
  std::vector<MatFile::Node> data_;  // per channel
  MatFile::Node timestamps_ = -1;
  std::vector<std::map<std::string, int>> label_index_;  // per channel (labels only)
  std::vector<std::vector<std::string>> label_names_;
  std::vector<std::size_t> label_names_written_;
  std::vector<MatFile::Node> channel_node_;
  std::size_t field_ = 0, rows_ = 0, block_rows_ = 0, blocks_ = 0;
};

}  // namespace forcesim::scenarios::recording
