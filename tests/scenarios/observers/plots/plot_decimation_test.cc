// The plots' min/max decimation against a brute-force pass over the same samples, and a run's
// decimated plot data against the CSV streams it summarises.
#include "scenarios/observers/plots/plot_decimation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "scenarios/observers/recording/csv_writer.h"
#include "tests/support/files.h"

namespace forcesim::scenarios::plots {
namespace {

namespace fs = std::filesystem;

// The plot files keep kPlotSignificantDigits: a number read back is the written one rounded there.
double PlotTolerance(double x) {
  return 0.5 * std::pow(10.0, 1 - recording::kPlotSignificantDigits) * std::abs(x) * (1 + 1e-9);
}
void ExpectPlotted(std::pair<double, double> plotted, std::pair<double, double> exact, const std::string& what) {
  EXPECT_NEAR(plotted.first, exact.first, PlotTolerance(exact.first)) << what;
  EXPECT_NEAR(plotted.second, exact.second, PlotTolerance(exact.second)) << what;
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int Column(const std::string& quantity) const {
    for (size_t c = 0; c < header.size(); ++c)
      if (recording::ColumnQuantity(header[c]) == quantity) return static_cast<int>(c);
    ADD_FAILURE() << "no column " << quantity;
    return 0;
  }
};

Table Read(const std::string& path) {
  Table t;
  recording::ReadCsvRows(path, [&](const std::vector<std::string>& fields, long line) {
    if (line == 1) {
      t.header = fields;
      return;
    }
    std::vector<double> row;
    for (const auto& f : fields) row.push_back(f == "nan" ? std::nan("") : std::strtod(f.c_str(), nullptr));
    t.rows.push_back(row);
  });
  return t;
}

TEST(MinMaxDecimator, RowsHoldEachBucketsExtremesAndOneTickBucketsEverySample) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  constexpr long kTicks = 1003;
  for (long per_bucket : {1L, 4L, 10L}) {
    MinMaxDecimator d(2, per_bucket);
    std::vector<std::vector<double>> samples(kTicks, std::vector<double>(2));
    for (long k = 0; k < kTicks; ++k) {
      samples[k][0] = normal(rng);
      samples[k][1] = (k % 7 == 0 || (k >= 400 && k < 440)) ? std::nan("") : normal(rng);  // gaps
      d.Add(k, 1e-3 * k, samples[k].data());
    }
    const std::string path = test_support::TestTempDir() + "decimated_" + std::to_string(per_bucket) + ".csv";
    d.Write(path, {"a", "b"});
    const Table t = Read(path);
    const long buckets = (kTicks + per_bucket - 1) / per_bucket;
    ASSERT_EQ(static_cast<long>(t.rows.size()), per_bucket == 1 ? kTicks : 2 * buckets);
    EXPECT_EQ(d.num_rows(), static_cast<long>(t.rows.size()));
    for (long b = 0; b < buckets; ++b) {
      const long first = b * per_bucket, last = std::min(kTicks, first + per_bucket) - 1;
      for (int s = 0; s < 2; ++s) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (long k = first; k <= last; ++k)
          if (std::isfinite(samples[k][s])) lo = std::min(lo, samples[k][s]), hi = std::max(hi, samples[k][s]);
        const auto& min_row = t.rows[per_bucket == 1 ? b : 2 * b];
        const auto& max_row = t.rows[per_bucket == 1 ? b : 2 * b + 1];
        EXPECT_NEAR(min_row[0], 1e-3 * first, PlotTolerance(1e-3 * first));
        EXPECT_NEAR(max_row[0], 1e-3 * last, PlotTolerance(1e-3 * last));
        if (std::isfinite(lo)) {
          EXPECT_NEAR(min_row[1 + s], lo, PlotTolerance(lo)) << "bucket " << b << " series " << s;
          EXPECT_NEAR(max_row[1 + s], hi, PlotTolerance(hi)) << "bucket " << b << " series " << s;
        } else {
          EXPECT_TRUE(std::isnan(min_row[1 + s]) && std::isnan(max_row[1 + s])) << "bucket " << b;
        }
      }
    }
  }
  EXPECT_EQ(MinMaxDecimator::TicksPerBucket(1500, 2000), 1);
  EXPECT_EQ(MinMaxDecimator::TicksPerBucket(6000, 2000), 6);  // 1000 buckets, 2000 rows
  for (long ticks : {2001L, 6001L, 60000L, 123457L}) {
    const long per_bucket = MinMaxDecimator::TicksPerBucket(ticks, 2000);
    EXPECT_LE(2 * ((ticks + per_bucket - 1) / per_bucket), 2000) << ticks;
  }
}

// Ticks may be skipped (the estimator's series are sampled at its own period): a bucket that gets
// one sample writes one row, unchanged.
TEST(MinMaxDecimator, ABucketWithOneSampleWritesOneRow) {
  MinMaxDecimator d(1, 4);
  const std::vector<std::pair<long, double>> samples = {{0, 1.0}, {1, -2.0}, {2, 5.0}, {3, 0.5},
                                                        {6, 7.0}, {8, 3.0},  {9, 4.0}};
  for (const auto& [tick, value] : samples) d.Add(tick, 0.1 * tick, &value);
  EXPECT_EQ(d.num_rows(), 5);
  const std::string path = test_support::TestTempDir() + "skipped.csv";
  d.Write(path, {"v"});
  const Table t = Read(path);
  const std::vector<std::pair<double, double>> expected = {{0.0, -2.0}, {0.3, 5.0}, {0.6, 7.0}, {0.8, 3.0}, {0.9, 4.0}};
  ASSERT_EQ(t.rows.size(), expected.size());
  for (size_t r = 0; r < expected.size(); ++r) {
    EXPECT_NEAR(t.rows[r][0], expected[r].first, PlotTolerance(expected[r].first)) << r;
    EXPECT_EQ(t.rows[r][1], expected[r].second) << r;
  }
}

// The series the plots draw carry the same extremes as the CSV streams of the run.
TEST(MinMaxDecimator, RunPlotDataKeepsTheStreamsExtremes) {
  config::Scenario s = config::DefaultScenario();
  s.duration = 2.5;  // the push starts at 2 s
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir() + "runs_plot_data";
  const observer::RunSummary summary = app::RunScenario(s, options);
  const Table truth = Read(summary.output_dir + "/truth.csv");
  const Table sensors = Read(summary.output_dir + "/sensors.csv");
  const Table estimates = Read(summary.output_dir + "/estimates.csv");
  auto extremes = [](const Table& t, int column) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& r : t.rows)
      if (std::isfinite(r[column])) lo = std::min(lo, r[column]), hi = std::max(hi, r[column]);
    return std::make_pair(lo, hi);
  };
  // Every column of each figure's file against the same quantity in the run's CSV stream.
  auto expect_file = [&](const std::string& file, const Table& source, size_t expected_columns) {
    const Table plotted = Read(summary.output_dir + "/plots/" + file);
    EXPECT_EQ(plotted.header.size(), expected_columns) << file;
    EXPECT_LE(plotted.rows.size(), 2001u) << file;
    EXPECT_GE(plotted.rows.size(), 1000u) << file;
    for (size_t c = 1; c < plotted.header.size(); ++c) {
      const std::string q = recording::ColumnQuantity(plotted.header[c]);
      ExpectPlotted(extremes(plotted, static_cast<int>(c)), extremes(source, source.Column(q)), file + ": " + q);
    }
    return plotted;
  };
  expect_file("ft_measured.csv", sensors, 1 + 12);
  expect_file("ft_predicted.csv", estimates, 1 + 12);
  const Table torques = expect_file("joint_torques_true.csv", truth, 1 + 6);
  expect_file("joint_torques_estimated.csv", estimates, 1 + 6);
  // the six joints whose true torque varies most: the pushed arm's and the torso's
  for (const std::string q : {"tau.l_elbow", "tau.l_shoulder_pitch", "tau.torso_pitch"})
    EXPECT_NE(std::find_if(torques.header.begin(), torques.header.end(),
                           [&](const std::string& h) { return recording::ColumnQuantity(h) == q; }),
              torques.header.end())
        << q;
  const Table plotted_estimates = Read(summary.output_dir + "/plots/external_forces.csv");
  ASSERT_EQ(plotted_estimates.header.size(), 1u + 6u);  // one graded sub-graph: true and estimated force
  // the estimated external force only where the estimate had a contact
  const int contacts = estimates.Column("external_hat.l_hand_dh_frame.contacts");
  const int fx = estimates.Column("external_hat.l_hand_dh_frame.wrench_on_link_at_point.force.x");
  Table touched = estimates;
  for (auto& r : touched.rows)
    if (r[contacts] == 0) r[fx] = std::nan("");
  const auto plotted = extremes(plotted_estimates, plotted_estimates.Column("external_hat.l_hand_dh_frame.force.x"));
  ExpectPlotted(plotted, extremes(touched, fx), "external force x");
  EXPECT_GT(plotted.second - plotted.first, 1.0);  // the push was there
  EXPECT_TRUE(fs::exists(summary.output_dir + "/plots/external_wrench.png"));
}

}  // namespace
}  // namespace forcesim::scenarios::plots