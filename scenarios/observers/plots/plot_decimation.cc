#include "scenarios/observers/plots/plot_decimation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "scenarios/observers/recording/csv_writer.h"

namespace forcesim::scenarios::plots {

MinMaxDecimator::MinMaxDecimator(int num_series, long ticks_per_bucket)
    : num_series_(num_series), ticks_per_bucket_(std::max(1L, ticks_per_bucket)), min_(num_series), max_(num_series) {
  if (num_series < 0) throw std::logic_error("MinMaxDecimator: negative series count");
}

long MinMaxDecimator::TicksPerBucket(long num_ticks, long max_rows) {
  // two rows per bucket once buckets hold more than one tick
  if (max_rows < 2 || num_ticks <= max_rows) return 1;
  return (2 * num_ticks + max_rows - 1) / max_rows;
}

void MinMaxDecimator::Add(long tick, double time, const double* values) {
  const long bucket = tick / ticks_per_bucket_;
  if (bucket != bucket_) {
    CloseBucket();
    bucket_ = bucket;
    first_time_ = time;
    single_sample_ = true;
    std::fill(min_.begin(), min_.end(), std::numeric_limits<double>::infinity());
    std::fill(max_.begin(), max_.end(), -std::numeric_limits<double>::infinity());
  } else {
    single_sample_ = false;
  }
  last_time_ = time;
  for (int s = 0; s < num_series_; ++s) {
    if (!std::isfinite(values[s])) continue;
    min_[s] = std::min(min_[s], values[s]);
    max_[s] = std::max(max_[s], values[s]);
  }
}

void MinMaxDecimator::CloseBucket() {
  if (bucket_ < 0) return;
  auto value = [](double v) { return std::isfinite(v) ? v : std::nan(""); };
  times_.push_back(first_time_);
  for (int s = 0; s < num_series_; ++s) rows_.push_back(value(min_[s]));
  if (single_sample_) return;
  times_.push_back(last_time_);
  for (int s = 0; s < num_series_; ++s) rows_.push_back(value(max_[s]));
}

long MinMaxDecimator::num_rows() const {
  return static_cast<long>(times_.size()) + (bucket_ < 0 ? 0 : (single_sample_ ? 1 : 2));
}

void MinMaxDecimator::Write(const std::string& path, const std::vector<std::string>& columns) const {
  std::vector<int> all(num_series_);
  for (int s = 0; s < num_series_; ++s) all[s] = s;
  Write(path, columns, all);
}

void MinMaxDecimator::Write(const std::string& path, const std::vector<std::string>& columns,
                            const std::vector<int>& series) const {
  if (static_cast<int>(columns.size()) != num_series_)
    throw std::logic_error(path + ": " + std::to_string(columns.size()) + " column names for " +
                           std::to_string(num_series_) + " series");
  std::vector<std::string> header{"time [s]"};
  for (int s : series) {
    if (s < 0 || s >= num_series_) throw std::logic_error(path + ": no series " + std::to_string(s));
    header.push_back(columns[s]);
  }
  recording::CsvWriter csv(path, header, recording::kPlotSignificantDigits);
  MinMaxDecimator open = *this;  // the open bucket is written without changing this one
  open.CloseBucket();
  for (size_t r = 0; r < open.times_.size(); ++r) {
    csv.Add(open.times_[r]);
    const double* row = &open.rows_[r * num_series_];
    for (int s : series) csv.Add(row[s]);
    csv.EndRow();
  }
  csv.Close();
}

}  // namespace forcesim::scenarios::plots