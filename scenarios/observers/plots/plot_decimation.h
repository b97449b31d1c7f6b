// Min/max decimation of time series for line plots: a long run at 1 kHz has far more samples
// than a plot has pixel columns, and a plotting program that reads every sample of every CSV
// column spends most of its time reading. Samples are grouped into buckets of consecutive ticks;
// each bucket keeps, per series, its smallest and largest finite value, written as two rows
// (the minimum at the bucket's first sample time, the maximum at its last), so a line through
// the rows draws the same envelope as one through every sample. NaN samples (no value that tick)
// are skipped; a bucket with none finite writes NaN. With one tick per bucket every sample is
// written once, unchanged.
#pragma once

#include <string>
#include <vector>

namespace forcesim::scenarios::plots {

class MinMaxDecimator {
 public:
  // num_series columns after the time; ticks_per_bucket >= 1.
  MinMaxDecimator(int num_series, long ticks_per_bucket);
  // The number of ticks per bucket that keeps `num_ticks` within about `max_rows` rows.
  static long TicksPerBucket(long num_ticks, long max_rows);

  // One sample per tick, in order of `tick` (ticks may be skipped); values[num_series()].
  void Add(long tick, double time, const double* values);
  // Writes "time,<columns>" and the rows; throws std::runtime_error naming the path when it
  // cannot be written, std::logic_error when columns.size() != num_series().
  void Write(const std::string& path, const std::vector<std::string>& columns) const;
  // The same with only the given series (indices, in the file's order): a plot's own small file,
  // which gnuplot reads once per curve. columns: every series' name.
  void Write(const std::string& path, const std::vector<std::string>& columns, const std::vector<int>& series) const;

  int num_series() const { return num_series_; }
  long num_rows() const;  // rows Write() would write

 private:
  void CloseBucket();
  int num_series_;
  long ticks_per_bucket_;
  long bucket_ = -1;  // bucket of the samples being gathered
  double first_time_ = 0, last_time_ = 0;
  bool single_sample_ = true;      // the open bucket holds one sample so far
  std::vector<double> min_, max_;  // the open bucket's
  std::vector<double> times_;      // per written row
  std::vector<double> rows_;       // num_series_ per written row
};

}  // namespace forcesim::scenarios::plots