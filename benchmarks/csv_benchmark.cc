// What a run's CSV files cost per number, against the floor: std::to_chars alone (the shortest
// text that reads back to the same double) on the same numbers. BM_CsvWriter is the whole path a
// run takes: the caller's Add()/EndRow(), the writer thread's formatting and the kernel's write
// into a file in $TMPDIR (or into /dev/null), timed by the processor time of every thread. Rows
// of 200 numbers, as wide as truth.csv; the numbers carry full mantissas and magnitudes from
// 1e-4 to 1e2, like a run's.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "scenarios/observers/recording/csv_writer.h"

namespace {

constexpr int kColumns = 200;
constexpr int kRows = 2000;

const std::vector<double>& Numbers() {
  static const std::vector<double> numbers = [] {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> mantissa(-1, 1);
    std::uniform_int_distribution<int> exponent(-4, 2);
    std::vector<double> v(static_cast<size_t>(kColumns) * kRows);
    for (double& x : v) x = mantissa(rng) * std::pow(10.0, exponent(rng));
    return v;
  }();
  return numbers;
}

std::string TempPath() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/forcesim_csv_benchmark_" + std::to_string(getpid()) + ".csv";
}

void BM_ToCharsShortest(benchmark::State& state) {
  const std::vector<double>& numbers = Numbers();
  std::vector<char> text(numbers.size() * 25);
  for (auto _ : state) {
    char* out = text.data();
    for (double x : numbers) {
      out = std::to_chars(out, out + 24, x).ptr;
      *out++ = ',';
    }
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(numbers.size()));
}
BENCHMARK(BM_ToCharsShortest)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// Arg 0: into /dev/null (the writer's own work: the caller's copy, the hand-over, the formatting);
// 1: into a new file (and the kernel's copy into the page cache).
void BM_CsvWriter(benchmark::State& state) {
  const std::vector<double>& numbers = Numbers();
  const std::vector<std::string> columns(kColumns, "x [m]");
  const std::string path = state.range(0) ? TempPath() : "/dev/null";
  for (auto _ : state) {
    forcesim::scenarios::recording::CsvWriter csv(path, columns);
    const double* x = numbers.data();
    for (int r = 0; r < kRows; ++r) {
      for (int c = 0; c < kColumns; ++c) csv.Add(*x++);
      csv.EndRow();
    }
    csv.Close();
    if (state.range(0)) std::remove(path.c_str());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(numbers.size()));
}
BENCHMARK(BM_CsvWriter)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
