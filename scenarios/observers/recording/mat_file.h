// A MATLAB v7.3 MAT-file written through HDF5: what MATLAB's `save -v7.3` writes and what
// `load`, matio and h5py read. The file is HDF5 behind a 512-byte MAT header; a MATLAB struct is a
// group, a numeric array a dataset, each with a MATLAB_class attribute. HDF5 stores dimensions
// slowest first, MATLAB fastest first: a MATLAB [rows x samples] matrix is the HDF5 dataset
// (samples, rows), which is why samples are appended along HDF5's first axis.
//
// One thread at a time: Debian's HDF5 is the serial build.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace forcesim::scenarios::recording {

class MatFile {
 public:
  using Node = std::int64_t;  // an HDF5 group or dataset (hid_t)

  // Throws std::runtime_error naming the path when the file cannot be created.
  explicit MatFile(const std::string& path);
  ~MatFile();  // closes the file; an error is printed on stderr (call Close() to see it)
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  Node root() const { return root_; }
  // A struct field `name` of the struct `parent` (a new struct), in the order they are added.
  Node AddStruct(Node parent, const std::string& name);
  // A char row vector (MATLAB stores characters as UTF-16 code units; these texts are ASCII or UTF-8
  // bytes, each byte a unit).
  void AddText(Node parent, const std::string& name, const std::string& text);
  // An n x 1 cell array of char row vectors (its elements live in the file's "#refs#" group, each
  // text once however many cells hold it).
  void AddTextCell(Node parent, const std::string& name, const std::vector<std::string>& texts);
  // Replaces an earlier AddTextCell of the same field (a list that grows during a run).
  void ReplaceTextCell(Node parent, const std::string& name, const std::vector<std::string>& texts);
  // A 1 x n double row vector.
  void AddRow(Node parent, const std::string& name, const std::vector<double>& values);
  // A rows x 0 double matrix that Append() extends by whole columns (samples): chunked by
  // chunk_samples, shuffled and deflated at `deflate_level` (0: stored as is).
  Node AddGrowingMatrix(Node parent, const std::string& name, int rows, int chunk_samples, int deflate_level);
  // Appends `samples` columns of a growing matrix (values[s * rows + r] is row r of sample s) as
  // one chunk, written directly: at most chunk_samples, and only the last append may have fewer.
  void Append(Node matrix, const double* values, std::size_t samples);
  // A list of texts as an attribute of `node` (variable-length strings; MATLAB ignores attributes
  // that are not its own, h5py reads them).
  void SetTextsAttribute(Node node, const std::string& name, const std::vector<std::string>& texts);
  // `name` in `parent` is the same object as `target` (an HDF5 hard link: stored once).
  void Link(Node parent, const std::string& name, Node target);

  // Writes what HDF5 holds in memory and the structs' field lists: a reader opening the file
  // afterwards (even if this process dies) sees everything appended so far.
  void Flush();
  // Flush(), then closes the file; throws std::runtime_error naming the path when a write failed.
  // Later calls do nothing; any other call after it is a std::logic_error.
  void Close();

  const std::string& path() const { return path_; }

 private:
  void Check(bool ok, const std::string& what) const;  // throws std::runtime_error naming path and what
  void WriteFieldLists();
  Node CreateTextDataset(Node parent, const std::string& name, const std::string& text);
  void AddUnsharedTextCell(Node parent, const std::string& name, const std::vector<std::string>& texts);
  // A text or cell already written with the same content is linked (HDF5 hard link), not rewritten:
  // most channels share their element names, units and frame with others.
  bool LinkShared(Node parent, const std::string& name, const std::string& key);
  void Share(Node parent, const std::string& name, const std::string& key);
  void Require() const;

  std::string path_;
  Node file_ = -1, root_ = -1, refs_ = -1;
  std::map<std::string, std::uint64_t> text_refs_;
  std::map<std::string, std::string>
      shared_;  // content -> the path of the dataset holding it  // "#refs#" texts (hobj_ref_t) by their text
  std::map<Node, std::vector<std::string>> fields_;  // struct -> its field names in order
  std::map<Node, std::size_t> fields_written_;       // struct -> how many of them MATLAB_fields holds
  std::vector<Node> open_;                           // groups and datasets to close
  struct Growing {
    std::size_t rows, chunk_samples;
    int deflate_level;
    std::size_t samples;  // columns so far
  };
  std::map<Node, Growing> growing_;
  std::vector<double> chunk_;  // Append()'s buffers, grown to the largest chunk once
  std::vector<unsigned char> shuffled_, compressed_;
  bool closed_ = false;
};

}  // namespace forcesim::scenarios::recording
