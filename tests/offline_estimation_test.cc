// The offline estimator reads a recorded sensor log and reproduces, bit for bit, what the
// estimator computed online from the same streams; bad logs are clear errors.
#include "scenarios/offline_estimation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenarios/runner.h"
#include "scenarios/scenario.h"

#include "tests/support/files.h"

namespace forcesim::scenarios {
namespace {

namespace fs = std::filesystem;

using test_support::ReadFile;

class OfflineEstimation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Scenario s = DefaultScenario();
    s.duration = 2.5;  // covers the push from t = 2 s
    s.output.video.enabled = false;
    RunOptions options;
    options.output_root = (fs::path(test_support::TestTempDir()) / "offline_source").string();
    run_dir_ = RunScenario(s, options).output_dir;
  }
  static std::string run_dir_;
};
std::string OfflineEstimation::run_dir_;

TEST_F(OfflineEstimation, ReproducesTheOnlineEstimatesExactly) {
  OfflineOptions o;
  o.sensors_csv = run_dir_ + "/sensors.csv";
  o.imu_has_angular_acceleration = true;  // the default scenario's IMU is ideal
  o.encoder_ticks_per_revolution = 0;     // ideal encoders, as online
  o.output_dir = (fs::path(test_support::TestTempDir()) / "offline_out").string();
  const OfflineSummary summary = RunOfflineEstimation(o);
  EXPECT_EQ(summary.rows, 2500);
  EXPECT_NEAR(summary.duration, 2.499, 1e-12);
  const std::string online = ReadFile(run_dir_ + "/estimates.csv");
  const std::string offline = ReadFile(summary.estimates_csv);
  ASSERT_FALSE(online.empty());
  EXPECT_TRUE(online == offline) << "offline estimates differ from the online ones";
  // the push of t >= 2 s reached the estimate through skin.csv
  EXPECT_NE(offline.find(",l_hand,1,"), std::string::npos);
  EXPECT_NE(summary.table.find("left arm mean"), std::string::npos);

  // The same plots as the run's: its decimated series equal, field by field, except the truth
  // (NaN offline).
  for (const char* png : {"ft_prediction.png", "joint_torques.png", "external_wrench.png"})
    EXPECT_TRUE(fs::exists(o.output_dir + "/plots/" + png)) << png;
  EXPECT_EQ(summary.plots.size(), 3u);
  // Each figure's data file: the columns both hold equal field by field, the truth NaN offline.
  // The joints drawn are chosen by the true torque online and by the estimated one offline, so
  // only the F/T files must have the same columns.
  auto read_fields = [](const std::string& path) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream text(ReadFile(path));
    for (std::string line; std::getline(text, line);) {
      std::vector<std::string> fields;
      std::stringstream s(line);
      for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
      rows.push_back(fields);
    }
    return rows;
  };
  for (const char* file : {"ft_measured.csv", "ft_predicted.csv", "joint_torques_estimated.csv", "external_forces.csv"}) {
    const auto online = read_fields(run_dir_ + "/plots/" + file);
    const auto offline = read_fields(o.output_dir + "/plots/" + file);
    ASSERT_GT(online.size(), 1000u) << file;
    ASSERT_EQ(online.size(), offline.size()) << file;
    if (std::string(file).rfind("ft_", 0) == 0) {
      EXPECT_EQ(online[0], offline[0]) << file;
    }
    long compared = 0, truth_fields = 0;
    for (size_t c = 0; c < offline[0].size(); ++c) {
      const auto in_online = std::find(online[0].begin(), online[0].end(), offline[0][c]);
      if (in_online == online[0].end()) continue;
      const size_t oc = in_online - online[0].begin();
      const bool truth = offline[0][c].rfind("external_true.", 0) == 0;
      for (size_t r = 1; r < offline.size(); ++r) {
        ASSERT_EQ(offline[r].size(), offline[0].size()) << file << " row " << r;
        if (truth) {
          EXPECT_EQ(offline[r][c], "nan") << file << " row " << r << " " << offline[0][c];
          ++truth_fields;
        } else {
          EXPECT_EQ(online[r][oc], offline[r][c]) << file << " row " << r << " " << offline[0][c];
          ++compared;
        }
      }
    }
    const long rows = static_cast<long>(offline.size()) - 1;
    EXPECT_GE(compared, 4 * rows) << file;  // the time and at least three series
    if (std::string(file) == "external_forces.csv") {
      EXPECT_EQ(truth_fields, 3 * rows);
    }
  }
  EXPECT_FALSE(fs::exists(o.output_dir + "/plots/joint_torques_true.csv"));  // no truth offline
}

TEST_F(OfflineEstimation, BadLogsNameFileLineAndColumn) {
  const std::string dir = (fs::path(test_support::TestTempDir()) / "bad_logs").string();
  fs::create_directories(dir);
  std::ifstream source(run_dir_ + "/sensors.csv");
  std::string header, row, row2;
  std::getline(source, header);
  std::getline(source, row);
  std::getline(source, row2);
  auto expect = [&](const std::string& text, const std::vector<std::string>& fragments) {
    const std::string path = dir + "/sensors.csv";
    std::ofstream(path) << text;
    OfflineOptions o;
    o.sensors_csv = path;
    o.skin_csv = run_dir_ + "/skin.csv";
    o.output_dir = dir + "/out";
    try {
      RunOfflineEstimation(o);
      ADD_FAILURE() << "expected an error";
    } catch (const std::runtime_error& e) {
      for (const auto& f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << f << " not in: " << e.what();
    }
  };
  // a missing column
  const std::string no_elbow = header.substr(0, header.find(",q.l_elbow")) +
                               header.substr(header.find(',', header.find(",q.l_elbow") + 1));
  expect(no_elbow + "\n" + row + "\n" + row2 + "\n", {"sensors.csv", "header", "missing column 'q.l_elbow'"});
  // a NaN in a stream
  std::string nan_row = row;
  const size_t first_comma = nan_row.find(',');
  nan_row.replace(first_comma + 1, nan_row.find(',', first_comma + 1) - first_comma - 1, "nan");
  expect(header + "\n" + nan_row + "\n" + row2 + "\n",
         {"sensors.csv", "line 2", "ft.l_leg_ft.force.x", "finite number", "'nan'"});
  // time that goes back
  expect(header + "\n" + row + "\n" + row + "\n", {"line 3", "time", "increasing"});
  // a short row
  expect(header + "\n" + row + "\n1,2,3\n", {"line 3", "fields"});
  // samples that are not uniform
  std::string late = row2;
  late.replace(0, late.find(','), "0.0025");
  expect(header + "\n" + row + "\n" + row2 + "\n" + late + "\n", {"line 3", "uniform sampling"});
}

}  // namespace
}  // namespace forcesim::scenarios
