#include "scenarios/observers/recording/mat_table_writer.h"

#include <iostream>
#include <set>
#include <stdexcept>

namespace forcesim::scenarios::recording {
namespace {

// Blocks between flushes of the file: what a killed process leaves is readable up to the last
// flush (a stop or an error closes the file whole). Every block costs 0.4 s of processor time
// and 5 MB on the default run.
constexpr std::size_t kFlushBlocks = 10;

std::string Joined(const std::vector<std::string>& path, const char* separator) {
  std::string s;
  for (size_t i = 0; i < path.size(); ++i) s += (i ? separator : "") + path[i];
  return s;
}

// The channel's struct under `parent`, its intermediate structs made once (`made`: by path). A
// path already taken by another channel, or by a struct of others, gets "_2", "_3", ...
MatFile::Node ChannelStruct(MatFile& file, MatFile::Node parent, std::vector<std::string> path,
                            std::map<std::string, MatFile::Node>& made, std::set<std::string>& channels) {
  for (std::string& p : path) p = MatFieldName(p);
  const std::string base = path.back();
  for (int n = 2; made.count(Joined(path, ".")) || channels.count(Joined(path, ".")); ++n)
    path.back() = base + "_" + std::to_string(n);
  MatFile::Node node = parent;
  std::vector<std::string> prefix;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    prefix.push_back(path[i]);
    const std::string key = Joined(prefix, ".");
    if (channels.count(key)) prefix.back() += "_of";  // a channel's name is not also a struct's
    auto it = made.find(Joined(prefix, "."));
    if (it == made.end()) it = made.emplace(Joined(prefix, "."), file.AddStruct(node, prefix.back())).first;
    node = it->second;
  }
  prefix.push_back(path.back());
  channels.insert(Joined(prefix, "."));
  return file.AddStruct(node, path.back());
}

}  // namespace

MatTableWriter::MatTableWriter(std::shared_ptr<MatFile> file, MatFile::Node parent, std::vector<std::string> columns,
                               ChannelPlanner planner, int block_samples, int deflate_level)
    : keep_(std::move(file)),
      file_(*keep_),
      parent_(parent),
      columns_(std::move(columns)),
      planner_(std::move(planner)),
      block_samples_(block_samples),
      deflate_level_(deflate_level) {
  if (columns_.empty() || columns_[0] != "time [s]")
    throw std::logic_error("a MAT table's first column is \"time [s]\"");
  first_texts_.resize(columns_.size());
  first_is_text_.assign(columns_.size(), false);
  first_numbers_.assign(columns_.size(), 0.0);
}

MatTableWriter::~MatTableWriter() {
  try {
    Close();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
  }
}

void MatTableWriter::Fail(const std::string& why) const { throw std::logic_error(file_.path() + ": " + why); }

TableWriter& MatTableWriter::Add(double value) {
  if (closed_ || field_ >= columns_.size()) Fail(closed_ ? "a field after Close()" : "a row with too many fields");
  if (!planned_) {
    first_numbers_[field_++] = value;
    return *this;
  }
  const Destination& d = destination_[field_];
  if (d.label) Fail("a number in the label column " + columns_[field_]);
  d.first[block_rows_ * d.stride] = value;
  ++field_;
  return *this;
}

TableWriter& MatTableWriter::Add(const std::string& text) {
  if (closed_ || field_ >= columns_.size()) Fail(closed_ ? "a field after Close()" : "a row with too many fields");
  if (!planned_) {
    first_is_text_[field_] = true;
    first_texts_[field_++] = text;
    return *this;
  }
  const Destination& d = destination_[field_];
  if (!d.label) Fail("a text in the number column " + columns_[field_]);
  const int c = channel_of_column_[field_];
  auto it = label_index_[c].find(text);  // find first: emplace would make a node every row
  if (it == label_index_[c].end()) {
    it = label_index_[c].emplace(text, static_cast<int>(label_names_[c].size()) + 1).first;
    label_names_[c].push_back(text);
  }
  d.first[block_rows_ * d.stride] = it->second;
  ++field_;
  return *this;
}

void MatTableWriter::EndRow() {
  if (field_ != columns_.size())
    throw std::logic_error(file_.path() + ": a MAT table row with " + std::to_string(field_) + " of " +
                           std::to_string(columns_.size()) + " fields");
  field_ = 0;
  if (!planned_) {
    Plan();
    for (size_t i = 0; i < columns_.size(); ++i) first_is_text_[i] ? Add(first_texts_[i]) : Add(first_numbers_[i]);
    field_ = 0;
  }
  ++rows_;
  if (++block_rows_ == static_cast<size_t>(block_samples_)) WriteBlock();
}

void MatTableWriter::Plan() {
  channels_ = planner_(columns_, first_is_text_);
  channel_of_column_.assign(columns_.size(), -1);
  std::map<std::string, MatFile::Node> made;
  std::set<std::string> taken;
  timestamps_ = file_.AddGrowingMatrix(parent_, "timestamps", 1, block_samples_, deflate_level_);
  file_.SetTextsAttribute(timestamps_, "csv_columns", {columns_[0]});
  time_block_.assign(block_samples_, 0.0);
  block_.resize(channels_.size());
  for (size_t k = 0; k < channels_.size(); ++k) {
    const MatChannel& c = channels_[k];
    for (int i = 0; i < c.count; ++i) channel_of_column_[c.first_column + i] = static_cast<int>(k);
    const MatFile::Node node = ChannelStruct(file_, parent_, c.path, made, taken);
    data_.push_back(file_.AddGrowingMatrix(node, "data", c.count, block_samples_, deflate_level_));
    file_.SetTextsAttribute(data_.back(), "csv_columns",  // the CSV headers of its elements
                            {columns_.begin() + c.first_column, columns_.begin() + c.first_column + c.count});
    file_.Link(node, "timestamps", timestamps_);
    file_.AddTextCell(node, "elements_names", c.elements);
    file_.AddTextCell(node, "units_of_measure", c.units);
    file_.AddText(node, "name", Joined(c.path, "::"));
    if (!c.frame.empty()) file_.AddText(node, "frame", c.frame);
    channel_node_.push_back(node);
    block_[k].assign(static_cast<size_t>(block_samples_) * c.count, 0.0);  // never reallocated
  }
  destination_.assign(columns_.size(), Destination{time_block_.data(), 1, false});
  for (size_t k = 0; k < channels_.size(); ++k)
    for (int e = 0; e < channels_[k].count; ++e)
      destination_[channels_[k].first_column + e] = {block_[k].data() + e, channels_[k].count, channels_[k].labels};
  label_index_.resize(channels_.size());
  label_names_.resize(channels_.size());
  label_names_written_.assign(channels_.size(), 0);
  planned_ = true;
}

void MatTableWriter::WriteBlock() {
  file_.Append(timestamps_, time_block_.data(), block_rows_);
  for (size_t k = 0; k < channels_.size(); ++k) {
    file_.Append(data_[k], block_[k].data(), block_rows_);
    if (channels_[k].labels && label_names_[k].size() != label_names_written_[k]) {
      file_.ReplaceTextCell(channel_node_[k], "labels", label_names_[k]);
      label_names_written_[k] = label_names_[k].size();
    }
  }
  block_rows_ = 0;
  if (++blocks_ % kFlushBlocks == 0) file_.Flush();
}

void MatTableWriter::Close() {
  if (closed_) return;
  closed_ = true;
  if (!planned_) {  // no row: the channels the headers give, empty
    Plan();
    for (size_t k = 0; k < channels_.size(); ++k)
      if (channels_[k].labels) file_.ReplaceTextCell(channel_node_[k], "labels", {});
  }
  if (block_rows_ > 0 || rows_ == 0) WriteBlock();
}

}  // namespace forcesim::scenarios::recording
