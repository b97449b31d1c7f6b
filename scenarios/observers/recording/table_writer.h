// A stream of a run as rows of fields, one column per quantity (its header names quantity, unit
// and frame: scenarios/OUTPUTS.md): what the recorders write, whatever the file format.
// CsvWriter writes it as a CSV file, MatTableWriter as channels of the run's MAT file, and
// TeeTableWriter as both.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

namespace forcesim::scenarios::recording {

class TableWriter {
 public:
  virtual ~TableWriter() = default;
  // Fields after Close() are a std::logic_error.
  virtual TableWriter& Add(double value) = 0;
  virtual TableWriter& Add(const std::string& text) = 0;  // a label column (no commas allowed)
  TableWriter& Add(const Eigen::Vector3d& v) { return Add(v.x()).Add(v.y()).Add(v.z()); }
  // Ends the row; throws std::logic_error if it does not have one field per column.
  virtual void EndRow() = 0;
  // Writes what is left; throws std::runtime_error naming the file when a write failed. Later
  // calls do nothing.
  virtual void Close() = 0;
  virtual std::size_t rows() const = 0;
};

// Both writers given the same fields.
class TeeTableWriter : public TableWriter {
 public:
  TeeTableWriter(std::unique_ptr<TableWriter> first, std::unique_ptr<TableWriter> second)
      : first_(std::move(first)), second_(std::move(second)) {}
  TableWriter& Add(double value) override {
    first_->Add(value);
    second_->Add(value);
    return *this;
  }
  TableWriter& Add(const std::string& text) override {
    first_->Add(text);
    second_->Add(text);
    return *this;
  }
  void EndRow() override {
    first_->EndRow();
    second_->EndRow();
  }
  void Close() override {
    first_->Close();
    second_->Close();
  }
  std::size_t rows() const override { return first_->rows(); }

 private:
  std::unique_ptr<TableWriter> first_, second_;
};

}  // namespace forcesim::scenarios::recording
