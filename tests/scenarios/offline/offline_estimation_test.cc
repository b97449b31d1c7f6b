// The offline estimator reads a recorded sensor log and reproduces, bit for bit, what the
// estimator computed online from the same streams; bad logs are clear errors.
#include "scenarios/offline/offline_estimation.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "models/robot_config/input_error.h"
#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/offline/reference_comparison.h"
#include "tests/support/files.h"

namespace forcesim::scenarios::offline {
namespace {

namespace fs = std::filesystem;

using test_support::ReadFile;

// Every row's fields of a CSV file (no quoting).
std::vector<std::vector<std::string>> CsvFields(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream text(ReadFile(path));
  for (std::string line; std::getline(text, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

class OfflineEstimation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config::Scenario s = config::DefaultScenario();
    s.duration = 2.5;  // covers the push from t = 2 s
    s.output.video.enabled = false;
    app::RunOptions options;
    options.output_root = (fs::path(test_support::TestTempDir()) / "offline_source").string();
    run_dir_ = app::RunScenario(s, options).output_dir;
  }
  static std::string run_dir_;
};
std::string OfflineEstimation::run_dir_;

TEST_F(OfflineEstimation, ReproducesTheOnlineEstimatesExactly) {
  OfflineOptions o;  // no option: the run's sensors.yaml says what its sensors and estimator were
  o.sensors_csv = run_dir_ + "/sensors.csv";
  o.output_dir = (fs::path(test_support::TestTempDir()) / "offline_out").string();
  const OfflineSummary summary = RunOfflineEstimation(o);
  EXPECT_EQ(summary.sensor_description, run_dir_ + "/sensors.yaml");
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
  for (const char* file :
       {"ft_measured.csv", "ft_predicted.csv", "joint_torques_estimated.csv", "external_forces.csv"}) {
    const auto online = CsvFields(run_dir_ + "/plots/" + file);
    const auto offline = CsvFields(o.output_dir + "/plots/" + file);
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

// A run with today's front end (wholeBodyDynamics' low-pass filters, 2 Hz on the F/T) writes it
// into sensors.yaml, and offline mode estimates as that run did, to the bit.
TEST(OfflineEstimationOfTodaysFrontEnd, ReproducesTheRunsLowPassEstimates) {
  config::Scenario s = config::DefaultScenario(
      {{"duration", "2.2"}, {"estimator", "{period: 0.01, front_end: whole_body_dynamics, low_pass: {ft_cutoff: 2}}"}});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = (fs::path(test_support::TestTempDir()) / "low_pass_run").string();
  options.plots = false;
  const std::string run = app::RunScenario(s, options).output_dir;
  EXPECT_NE(ReadFile(run + "/sensors.yaml").find("low_pass: {ft_cutoff: 2, imu_cutoff: 3"), std::string::npos);
  OfflineOptions o;
  o.sensors_csv = run + "/sensors.csv";
  o.output_dir = run + "/offline";
  o.plots = false;
  const OfflineSummary summary = RunOfflineEstimation(o);
  const std::string online = ReadFile(run + "/estimates.csv");
  ASSERT_FALSE(online.empty());
  EXPECT_TRUE(online == ReadFile(summary.estimates_csv)) << "offline estimates differ from the online ones";
  EXPECT_NE(summary.table.find("front end: wholeBodyDynamics' low-pass filters, F/T 2 Hz, IMU 3 Hz, joint velocities "
                               "3 Hz, joint accelerations zero (as the run's)"),
            std::string::npos)
      << summary.table;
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
      for (const auto& f : fragments)
        EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << f << " not in: " << e.what();
    }
  };
  // a missing column
  const std::string no_elbow =
      header.substr(0, header.find(",q.l_elbow")) + header.substr(header.find(',', header.find(",q.l_elbow") + 1));
  expect(no_elbow + "\n" + row + "\n" + row2 + "\n", {"sensors.csv", "header", "missing column 'q.l_elbow'"});
  // a stream's value that is no number (a NaN is a sensor's fault, flagged: see below)
  std::string bad_row = row;
  const size_t first_comma = bad_row.find(',');
  bad_row.replace(first_comma + 1, bad_row.find(',', first_comma + 1) - first_comma - 1, "1.5x");
  expect(header + "\n" + bad_row + "\n" + row2 + "\n",
         {"sensors.csv", "line 2", "ft.l_leg_ft.force.x", "expected a number", "'1.5x'"});
  // a time that is not finite
  std::string nan_time = row;
  nan_time.replace(0, first_comma, "nan");
  expect(header + "\n" + nan_time + "\n" + row2 + "\n", {"line 2", "time", "finite number", "'nan'"});
  // time that goes back
  expect(header + "\n" + row + "\n" + row + "\n", {"line 3", "time", "increasing"});
  // a short row
  expect(header + "\n" + row + "\n1,2,3\n", {"line 3", "fields"});
  // a quantity given twice: which one to read is not known
  const std::string x =
      header.substr(header.find(",ft.l_leg_ft.force.x"),
                    header.find(',', header.find(",ft.l_leg_ft.force.x") + 1) - header.find(",ft.l_leg_ft.force.x"));
  expect(header + x + "\n" + row + ",999\n" + row2 + ",999\n",
         {"sensors.csv", "header", "column 'ft.l_leg_ft.force.x' appears twice", "columns 2 and"});
  // samples that are not uniform
  std::string late = row2;
  late.replace(0, late.find(','), "0.0025");
  expect(header + "\n" + row + "\n" + row2 + "\n" + late + "\n", {"line 3", "uniform sampling"});
}

// Without sensors.yaml (a log from elsewhere) the defaults hold, and the summary says so; the
// options alone give the run's estimates back.
// A sensor's NaN in a log (the right arm's F/T force x, 50 rows from t = 1 s) is the sensor's
// fault, not bad input: the estimator flags it at those rows' updates; the two sub-graphs the
// sensor bounds are NaN there, every other estimate is the online run's to the bit.
TEST_F(OfflineEstimation, ASensorsNanInTheLogIsFlaggedNotRefused) {
  const std::string dir = (fs::path(test_support::TestTempDir()) / "nan_log").string();
  fs::create_directories(dir);
  std::ifstream source(run_dir_ + "/sensors.csv");
  std::ofstream faulty(dir + "/sensors.csv");
  std::string line;
  size_t column = 0;
  long rows = 0, nan_rows = 0;
  for (long n = 0; std::getline(source, line); ++n) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    if (n == 0) {
      column = std::find_if(f.begin(), f.end(),
                            [](const std::string& h) { return h.rfind("ft.r_arm_ft.force.x", 0) == 0; }) -
               f.begin();
      ASSERT_LT(column, f.size());
    } else {
      ++rows;
      const double t = std::stod(f[0]);
      if (t >= 1.0 - 1e-9 && t < 1.05 - 1e-9) f[column] = "nan", ++nan_rows;
    }
    for (size_t c = 0; c < f.size(); ++c) faulty << (c ? "," : "") << f[c];
    faulty << "\n";
  }
  faulty.close();
  ASSERT_EQ(nan_rows, 50);
  fs::copy_file(run_dir_ + "/sensors.yaml", dir + "/sensors.yaml", fs::copy_options::overwrite_existing);
  fs::copy_file(run_dir_ + "/skin.csv", dir + "/skin.csv", fs::copy_options::overwrite_existing);
  OfflineOptions o;
  o.sensors_csv = dir + "/sensors.csv";
  o.output_dir = dir + "/out";
  const OfflineSummary summary = RunOfflineEstimation(o);
  EXPECT_TRUE(summary.stopped.empty()) << summary.stopped;
  EXPECT_EQ(summary.rows, rows);
  EXPECT_NE(summary.table.find("input flags: ft.r_arm_ft at 50 updates, the first at t = 1 s"), std::string::npos)
      << summary.table;
  // the right arm's torques NaN at those rows, the left knee's as online
  const auto online = CsvFields(run_dir_ + "/estimates.csv");
  const auto offline = CsvFields(o.output_dir + "/estimates.csv");
  ASSERT_EQ(online.size(), offline.size());
  auto col = [&](const std::string& prefix) {
    return std::find_if(offline[0].begin(), offline[0].end(),
                        [&](const std::string& h) { return h.rfind(prefix, 0) == 0; }) -
           offline[0].begin();
  };
  const size_t elbow = col("tau_hat.r_elbow "), knee = col("tau_hat.l_knee ");
  long nan_elbow = 0;
  for (size_t r = 1; r < offline.size(); ++r) {
    const double t = std::stod(offline[r][0]);
    const bool faulty_row = t >= 1.0 - 1e-9 && t < 1.05 - 1e-9;
    const bool nan = std::isnan(std::stod(offline[r][elbow]));  // written nan or -nan
    nan_elbow += nan;
    EXPECT_EQ(nan, faulty_row) << t;
    EXPECT_EQ(offline[r][knee], online[r][knee]) << t;
  }
  EXPECT_EQ(nan_elbow, 50);
}

TEST_F(OfflineEstimation, WithoutTheRunsDescriptionTheOptionsDecide) {
  OfflineOptions o;
  o.sensors_csv = run_dir_ + "/sensors.csv";
  o.use_sensor_description = false;
  o.plots = false;
  o.output_dir = (fs::path(test_support::TestTempDir()) / "offline_defaults").string();
  const OfflineSummary defaults = RunOfflineEstimation(o);
  EXPECT_TRUE(defaults.sensor_description.empty());
  EXPECT_NE(defaults.table.find("offline mode's defaults (--no-sensors-yaml)"), std::string::npos) << defaults.table;
  EXPECT_NE(defaults.table.find("encoders 200000 ticks/rev"), std::string::npos) << defaults.table;
  const std::string online = ReadFile(run_dir_ + "/estimates.csv");
  EXPECT_NE(ReadFile(defaults.estimates_csv), online);  // the real robot's defaults differentiate otherwise
  o.imu_has_angular_acceleration = true;                // the default scenario's IMU is ideal
  o.encoder_ticks_per_revolution = 0;                   // ideal encoders, as online
  o.output_dir = (fs::path(test_support::TestTempDir()) / "offline_options").string();
  EXPECT_EQ(ReadFile(RunOfflineEstimation(o).estimates_csv), online);
}

// A run of the thesis-era robot: estimator every 10 ms on 1 ms rows, F/T offsets calibrated at
// start-up, 4096-tick encoders, a gyro-differentiated IMU: its sensors.yaml alone makes offline
// mode estimate as the run did, to the bit, and grade Table 4.1 over the same ticks.
TEST(OfflineEstimationOfTheThesisRobot, FollowsTheRunsPeriodAndOffsetCalibration) {
  config::Scenario s = config::LoadScenarioFile(std::string(FORCESIM_SOURCE_DIR) + "/scenarios/yoga_realistic.yaml",
                                                {{"duration", "1.2"}});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = (fs::path(test_support::TestTempDir()) / "thesis_robot").string();
  options.plots = false;
  const observer::RunSummary run = app::RunScenario(s, options);
  const std::string yaml = ReadFile(run.output_dir + "/sensors.yaml");
  ASSERT_NE(yaml.find("period: 0.01"), std::string::npos) << yaml;
  ASSERT_NE(yaml.find("ft_offset_calibration_samples: 10"), std::string::npos) << yaml;
  ASSERT_NE(yaml.find("ticks_per_revolution: 4096"), std::string::npos) << yaml;
  OfflineOptions o;
  o.sensors_csv = run.output_dir + "/sensors.csv";
  o.plots = false;
  o.output_dir = run.output_dir + "_offline";
  const OfflineSummary offline = RunOfflineEstimation(o);
  const std::string online = ReadFile(run.output_dir + "/estimates.csv");
  ASSERT_GT(online.size(), 1000u);
  EXPECT_TRUE(ReadFile(offline.estimates_csv) == online) << "offline estimates differ from the online ones";
  // the same Table 4.1: every limb's rows as the run printed them
  for (const char* limb : {"right arm mean", "left arm sigma", "right leg mean", "left leg sigma"}) {
    const size_t in_offline = offline.table.find(limb), in_run = run.table.find(limb);
    ASSERT_NE(in_offline, std::string::npos) << limb << " not in:\n" << offline.table;
    ASSERT_NE(in_run, std::string::npos) << limb << " not in:\n" << run.table;
    EXPECT_EQ(offline.table.substr(in_offline, offline.table.find('\n', in_offline) - in_offline),
              run.table.substr(in_run, run.table.find('\n', in_run) - in_run));
  }
}

// The comparison by hand: a reference that is the estimate shifted by 7 samples plus an offset of
// 2: RMS includes the offset, the mean-removed RMS and the lag find the shift, and the correlation
// at the best lag is 1.
TEST(ReferenceComparison, FindsTheOffsetAndTheLag) {
  ReferenceComparison comparison({"j"});
  std::vector<double> signal(400);
  for (size_t k = 0; k < signal.size(); ++k) signal[k] = std::sin(0.05 * k) + 0.3 * std::sin(0.21 * k);
  for (size_t k = 7; k < signal.size(); ++k) comparison.Add({signal[k]}, {signal[k - 7] + 2.0});
  const ReferenceAgreement a = comparison.Agreements(20)[0];
  EXPECT_EQ(a.samples, 393);
  EXPECT_EQ(a.best_lag, 7);  // the estimate at k is the reference at k + 7
  EXPECT_NEAR(a.best_correlation, 1.0, 1e-12);
  EXPECT_LT(a.correlation, 0.99);
  EXPECT_GT(a.rms, 1.9);
  EXPECT_LT(a.rms_centred, a.rms - 1.5);  // the offset of 2 is gone
  EXPECT_NEAR(LaggedCorrelation(signal, signal, 0), 1.0, 1e-12);
}

// Offline estimates graded against columns of the log: the run's true joint torques, written
// into its sensors.csv as tau_robot.<joint> and, once more, 20 ms late as tau_late.<joint>.
TEST_F(OfflineEstimation, GradesAgainstAColumnOfTheLog) {
  const std::string sensors = ReadFile(run_dir_ + "/sensors.csv"), truth = ReadFile(run_dir_ + "/truth.csv");
  std::istringstream s_lines(sensors), t_lines(truth);
  std::string s_line, t_line;
  std::getline(s_lines, s_line);
  std::getline(t_lines, t_line);
  std::vector<size_t> tau;
  std::vector<std::string> names;
  {
    std::istringstream header(t_line);
    std::string cell;
    for (size_t c = 0; std::getline(header, cell, ','); ++c)
      if (cell.rfind("tau.", 0) == 0) tau.push_back(c), names.push_back(cell.substr(4, cell.find(' ') - 4));
  }
  ASSERT_EQ(tau.size(), 32u);
  std::ofstream out(test_support::TestTempDir() + "with_reference.csv");
  out << s_line;
  for (const std::string& n : names) out << ",tau_robot." << n << " [N m]";
  for (const std::string& n : names) out << ",tau_late." << n << " [N m]";
  out << "\n";
  std::vector<std::vector<std::string>> history;
  while (std::getline(s_lines, s_line) && std::getline(t_lines, t_line)) {
    std::vector<std::string> cells;
    std::istringstream row(t_line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    history.push_back(cells);
    const auto& late = history[history.size() > 20 ? history.size() - 21 : 0];
    out << s_line;
    for (size_t c : tau) out << "," << cells[c];
    for (size_t c : tau) out << "," << late[c];
    out << "\n";
  }
  out.close();
  OfflineOptions o;
  o.sensors_csv = test_support::TestTempDir() + "with_reference.csv";
  o.sensor_description = run_dir_ + "/sensors.yaml";
  o.skin_csv = run_dir_ + "/skin.csv";
  o.plots = false;
  o.output_dir = test_support::TestTempDir() + "reference";
  for (const char* prefix : {"tau_robot.", "tau_late."}) {
    o.reference_prefix = prefix;
    const std::string table = RunOfflineEstimation(o).table;
    ASSERT_NE(table.find(std::string("against the log's ") + prefix), std::string::npos) << table;
    const size_t row = table.find("\nl_shoulder_pitch ", table.find("against the log's"));
    ASSERT_NE(row, std::string::npos) << table;
    std::istringstream fields(table.substr(row + 1));
    std::string joint;
    double rms, corr, rms_centred, lag, corr_there;
    fields >> joint >> rms >> corr >> rms_centred >> lag >> corr_there;
    EXPECT_GT(corr_there, 0.99) << prefix;  // the estimator follows the truth
    EXPECT_NEAR(lag, prefix[4] == 'l' ? 0.020 : 0.0, 0.0015) << prefix;
  }
  o.reference_prefix = "tau_nowhere.";
  EXPECT_THROW(RunOfflineEstimation(o), std::runtime_error);
}

// The joint torques (tau_hat.* columns) of an estimates.csv, row by row.
std::vector<std::vector<double>> JointTorqueColumns(const std::string& csv) {
  std::istringstream in(ReadFile(csv));
  std::string line, cell;
  std::getline(in, line);
  std::vector<bool> keep;
  for (std::istringstream header(line); std::getline(header, cell, ',');) keep.push_back(cell.rfind("tau", 0) == 0);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    rows.emplace_back();
    size_t k = 0;
    for (std::istringstream row(line); std::getline(row, cell, ','); ++k)
      if (k < keep.size() && keep[k]) rows.back().push_back(std::stod(cell));
  }
  return rows;
}

// From row `first` on (the differentiators' windows filled); `where` receives the worst row and column.
double LargestDifference(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b,
                         size_t first, std::string* where = nullptr) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t r = first; r < std::min(a.size(), b.size()); ++r)
    for (size_t k = 0; k < std::min(a[r].size(), b[r].size()); ++k)
      if (std::abs(a[r][k] - b[r][k]) > worst) {
        worst = std::abs(a[r][k] - b[r][k]);
        if (where) *where = "row " + std::to_string(r) + ", torque column " + std::to_string(k);
      }
  return worst;
}

// The scenario run as `name` into <temp>/<folder>, its F/T sensors reading an offset of
// (1, -2, 3) N and (0.1, 0.2, -0.3) N m when `offset`; returns its folder.
std::string RunWithFtOffsets(config::Scenario s, const std::string& name, bool offset, const std::string& folder) {
  s.output.video.enabled = false;
  s.name = name;
  if (offset) {
    s.noise.ft.force.offset << 1.0, -2.0, 3.0;
    s.noise.ft.torque.offset << 0.1, 0.2, -0.3;
  }
  app::RunOptions options;
  options.output_root = (fs::path(test_support::TestTempDir()) / folder).string();
  options.plots = false;
  return app::RunScenario(s, options).output_dir;
}

// F/T offsets known beforehand (--ft-offsets): a run whose sensors read a fixed offset, replayed
// with that offset given, gives the estimates of the same run on offset-free sensors; without it
// the torques are off; an unknown sensor in the file is an input error naming file and field.
TEST(OfflineEstimationWithGivenOffsets, SubtractsThemFromEveryReading) {
  const auto run = [](const std::string& name, bool offset) {
    config::Scenario s = config::DefaultScenario();
    s.duration = 1.0;
    return RunWithFtOffsets(s, name, offset, "given_offsets");
  };
  const std::string clean = run("clean", false), biased = run("biased", true);
  const std::string offsets = test_support::TestTempDir() + "offsets.yaml";
  std::ofstream file(offsets);
  for (const char* sensor : {"l_arm_ft", "r_arm_ft", "l_leg_ft", "r_leg_ft"})
    file << sensor << ": {force: [1.0, -2.0, 3.0], torque: [0.1, 0.2, -0.3]}\n";
  file.close();
  const auto replay = [&](const std::string& dir, const std::string& ft_offsets, const std::string& out) {
    OfflineOptions o;
    o.sensors_csv = dir + "/sensors.csv";
    o.use_sensor_description = false;  // the same estimator settings for all, no start-up calibration
    o.ft_offsets = ft_offsets;
    o.plots = false;
    o.output_dir = test_support::TestTempDir() + out;
    return JointTorqueColumns(RunOfflineEstimation(o).estimates_csv);
  };
  const auto reference = replay(clean, "", "clean_offline");
  EXPECT_LT(LargestDifference(reference, replay(biased, offsets, "given"), 0), 1e-9) << "N m";
  EXPECT_GT(LargestDifference(reference, replay(biased, "", "not_given"), 0), 0.1) << "N m";
  std::ofstream(offsets) << "l_wrist_ft: {force: [1, 2, 3]}\n";
  try {
    replay(biased, offsets, "bad");
    FAIL() << "an unknown sensor was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(offsets + ": l_wrist_ft: unknown F/T sensor"), std::string::npos) << e.what();
  }
}

// F/T offsets from a window of the log (--ft-offsets-window): iCubGenova02 on its left foot
// standing still, every sensor reading a fixed offset; over 5.7 to 6.4 s, declared touching the
// world at l_sole only, the window gives each of the six sensors' offsets (the legs' and feet's
// from their proximal side, the foot being touched), writes them as an --ft-offsets file, and the
// whole log's estimates are then those of the offset-free log. A window outside the log and an
// unknown contact link are input errors naming the option.
TEST(OfflineEstimationWithGivenOffsets, AWindowOnOneFootGivesEverySensorsOffset) {
  const auto run = [](const std::string& name, bool offset) {
    return RunWithFtOffsets(
        config::LoadScenarioFile(std::string(FORCESIM_SOURCE_DIR) + "/scenarios/icub_genova02_one_foot.yaml",
                                 {{"duration", "8.0"}}),
        name, offset, "window");
  };
  const std::string clean = run("clean", false), biased = run("biased", true);
  const auto options = [&](const std::string& dir, const std::string& out) {
    OfflineOptions o;
    o.sensors_csv = dir + "/sensors.csv";
    o.robot_config = std::string(FORCESIM_MODELS_DIR) + "/icub_genova02/robot.yaml";
    o.base_link = "l_sole";
    o.use_sensor_description = false;
    o.encoder_ticks_per_revolution = 0;  // ideal encoders
    o.plots = false;
    o.output_dir = test_support::TestTempDir() + out;
    return o;
  };
  const auto reference = JointTorqueColumns(RunOfflineEstimation(options(clean, "clean_offline")).estimates_csv);
  OfflineOptions o = options(biased, "windowed");
  o.ft_offset_window = std::make_pair(5.7, 6.4);
  o.window_contacts = {"l_sole"};
  const OfflineSummary summary = RunOfflineEstimation(o);
  EXPECT_NE(summary.table.find("F/T offsets from the window 5.7 to 6.4 s, touching the world at l_sole: " +
                               o.output_dir + "/ft_offsets.yaml\n"),
            std::string::npos)
      << summary.table;
  const YAML::Node offsets = YAML::LoadFile(o.output_dir + "/ft_offsets.yaml");
  double worst_force = 0, worst_torque = 0;
  for (const char* sensor : {"l_arm_ft", "r_arm_ft", "l_leg_ft", "r_leg_ft", "l_foot_ft", "r_foot_ft"}) {
    ASSERT_TRUE(offsets[sensor]) << sensor;
    const Eigen::Vector3d f(offsets[sensor]["force"][0].as<double>(), offsets[sensor]["force"][1].as<double>(),
                            offsets[sensor]["force"][2].as<double>());
    const Eigen::Vector3d t(offsets[sensor]["torque"][0].as<double>(), offsets[sensor]["torque"][1].as<double>(),
                            offsets[sensor]["torque"][2].as<double>());
    worst_force = std::max(worst_force, (f - Eigen::Vector3d(1, -2, 3)).norm());
    worst_torque = std::max(worst_torque, (t - Eigen::Vector3d(0.1, 0.2, -0.3)).norm());
  }
  // Measured 0.76 N and 0.41 N m, on the left foot's sensor: the sole assumed level tilts 0.0024
  // rad into the soft floor by then, and 33 kg x 9.81 m/s^2 x 0.0024 = 0.76 N of the robot's
  // weight goes sideways; the arms' sensors, with 1.5 kg beyond each, are within 0.05 N.
  EXPECT_LT(worst_force, 1.0) << "N";
  EXPECT_LT(worst_torque, 0.5) << "N m";
  EXPECT_LT(LargestDifference(reference, JointTorqueColumns(summary.estimates_csv), 500), 0.5) << "N m";  // 0.35
  o.ft_offset_window.reset();
  o.window_contacts.clear();
  EXPECT_GT(LargestDifference(reference, JointTorqueColumns(RunOfflineEstimation(o).estimates_csv), 500), 0.1);
  auto error = [&](std::pair<double, double> window, const std::string& link) {
    o.ft_offset_window = window;
    o.window_contacts = {link};
    try {
      RunOfflineEstimation(o);
    } catch (const robot::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error({6.0, 9.0}, "l_sole").find("--ft-offsets-window: 6 9: expected T0 <= T1 inside the log"),
            std::string::npos);
  EXPECT_NE(error({6.0, 7.0}, "l_toe").find("--window-contacts: unknown link 'l_toe'"), std::string::npos);
}

// iCubGenova02 standing still (ideal sensors), replayed with its kinematics from the left sole
// assumed fixed (--base-link l_sole, gravity along the sole's -z) instead of the head IMU: the
// same joint torques to within the sole's sinking into the floor; gravity the wrong way round
// changes them by tens of N m; the standing foot can change during the log; an unknown link is
// refused naming the option.
TEST(OfflineEstimationOfIcubGenova02, KinematicsFromTheStandingSoleAgreeWithTheImus) {
  config::Scenario s = config::LoadScenarioFile(
      std::string(FORCESIM_SOURCE_DIR) + "/scenarios/icub_genova02_stand.yaml", {{"duration", "1.0"}});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = (fs::path(test_support::TestTempDir()) / "icub_genova02").string();
  options.plots = false;
  const observer::RunSummary run = app::RunScenario(s, options);
  const auto replay = [&](const std::string& name, const std::string& base_link, const Eigen::Vector3d& gravity,
                          std::vector<std::pair<double, std::string>> switches = {}) {
    OfflineOptions o;
    o.sensors_csv = run.output_dir + "/sensors.csv";
    o.robot_config = std::string(FORCESIM_MODELS_DIR) + "/icub_genova02/robot.yaml";
    o.base_link = base_link;
    o.base_link_switches = std::move(switches);
    o.gravity_in_base = gravity;
    o.plots = false;
    o.output_dir = run.output_dir + "_" + name;
    const OfflineSummary summary = RunOfflineEstimation(o);
    if (!base_link.empty()) {
      EXPECT_NE(summary.table.find("the fixed link " + base_link), std::string::npos);
    }
    return JointTorqueColumns(summary.estimates_csv);
  };
  const auto imu = replay("imu", "", Eigen::Vector3d(0, 0, -9.81));
  const auto sole = replay("sole", "l_sole", Eigen::Vector3d(0, 0, -9.81));
  const auto upside_down = replay("upside_down", "l_sole", Eigen::Vector3d(0, 0, 9.81));
  ASSERT_GT(imu.size(), 900u);
  ASSERT_EQ(imu[0].size(), 32u);
  std::string where;
  EXPECT_LT(LargestDifference(imu, sole, 300, &where), 0.05) << "N m at " << where;
  // gravity acts only on the links between each joint and its nearest sensor: a few N m
  EXPECT_GT(LargestDifference(imu, upside_down, 300), 2.0) << "N m";
  std::cout << "from the sole: " << LargestDifference(imu, sole, 300)
            << " N m from the IMU's; gravity reversed: " << LargestDifference(imu, upside_down, 300) << " N m\n";
  // The standing foot changes at 0.5 s (--base-link-switch 0.5:r_sole): up to then the left
  // sole's estimates, from then on the right sole's, to the bit (both soles are on the floor
  // here, so the two agree within the soles' sinking into it).
  const auto right = replay("right", "r_sole", Eigen::Vector3d(0, 0, -9.81));
  const auto switched = replay("switched", "l_sole", Eigen::Vector3d(0, 0, -9.81), {{0.5, "r_sole"}});
  ASSERT_EQ(switched.size(), sole.size());
  for (size_t r = 0; r < switched.size(); ++r) ASSERT_EQ(switched[r], r < 500 ? sole[r] : right[r]) << "row " << r;
  EXPECT_LT(LargestDifference(sole, right, 300), 0.05) << "N m";
  EXPECT_GT(LargestDifference(sole, right, 300), 0.0) << "N m: the two soles' kinematics differ";
  for (const auto& [switches, expected] :
       std::vector<std::pair<std::vector<std::pair<double, std::string>>, std::string>>{
           {{{0.5, "r_toe"}}, "--base-link-switch 0.5:r_toe: --base-link: unknown link 'r_toe'"},
           {{{0.5, "r_sole"}, {0.3, "l_sole"}}, "--base-link-switch: 0.3:l_sole: expected times that increase"}}) {
    try {
      replay("bad_switch", "l_sole", Eigen::Vector3d(0, 0, -9.81), switches);
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const robot::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  try {
    replay("unknown", "no_such_link", Eigen::Vector3d(0, 0, -9.81));
    FAIL() << "an unknown base link was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("--base-link: unknown link 'no_such_link'"), std::string::npos) << e.what();
  }
}

// A run that records every second tick (output.csv_every_ticks: 2): with the estimator every 4 ms,
// offline mode estimates every second row and gives the run's estimates; with the estimator every
// 3 ms, not a multiple of the rows' 2 ms, it estimates every row and says why they differ.
TEST(OfflineEstimationOfTheThesisRobot, LogsRecordedEverySecondTick) {
  for (const char* period : {"0.004", "0.003"}) {
    config::Scenario s = config::DefaultScenario({{"duration", "0.6"},
                                                  {"output.csv_every_ticks", "2"},
                                                  {"estimator.period", period},
                                                  {"name", std::string("every_second_tick_") + period}});
    s.output.video.enabled = false;
    app::RunOptions options;
    options.output_root = (fs::path(test_support::TestTempDir()) / "decimated").string();
    options.plots = false;
    const observer::RunSummary run = app::RunScenario(s, options);
    OfflineOptions o;
    o.sensors_csv = run.output_dir + "/sensors.csv";
    o.plots = false;
    o.output_dir = run.output_dir + "_offline";
    const OfflineSummary offline = RunOfflineEstimation(o);
    EXPECT_EQ(offline.rows, std::string(period) == "0.004" ? 150 : 300) << period;
    const size_t unlike = offline.table.find("unlike the run's estimator: it ran every 0.003 s, not a multiple");
    if (std::string(period) == "0.004") {
      EXPECT_EQ(unlike, std::string::npos) << offline.table;
      EXPECT_TRUE(ReadFile(offline.estimates_csv) == ReadFile(run.output_dir + "/estimates.csv"))
          << "offline estimates differ from the online ones";
    } else {
      EXPECT_NE(unlike, std::string::npos) << offline.table;
    }
  }
}

// Stopped by a signal, or by a bad row part-way: the estimates hold every row before it, the
// summary says why, and nothing of an earlier estimation into the same folder stays beside them.
TEST_F(OfflineEstimation, AStopOrABadRowLeavesCompleteFilesAndASummarySayingWhy) {
  const std::string dir = (fs::path(test_support::TestTempDir()) / "offline_stop").string();
  OfflineOptions o;
  o.sensors_csv = run_dir_ + "/sensors.csv";
  o.output_dir = dir + "/out";
  o.plots = false;
  fs::create_directories(o.output_dir + "/plots");
  std::ofstream(o.output_dir + "/plots/joint_torques.png") << "an earlier estimation's";
  std::ofstream(o.output_dir + "/summary.txt") << "an earlier estimation's";
  std::ofstream(o.output_dir + "/notes.txt") << "the user's";
  std::atomic<bool> stop{true};  // set before the first row: nothing estimated
  o.stop = &stop;
  const OfflineSummary stopped = RunOfflineEstimation(o);
  EXPECT_EQ(stopped.rows, 0);
  EXPECT_NE(stopped.stopped.find("stopped by a signal"), std::string::npos) << stopped.stopped;
  EXPECT_NE(ReadFile(o.output_dir + "/summary.txt").find("STOPPED: stopped by a signal"), std::string::npos);
  EXPECT_FALSE(fs::exists(o.output_dir + "/plots/joint_torques.png"));
  EXPECT_EQ(ReadFile(o.output_dir + "/notes.txt"), "the user's");

  // a bad number in row 201 of 2500: 200 rows estimated, the error rethrown after the summary
  std::ifstream source(run_dir_ + "/sensors.csv");
  std::ostringstream log;
  std::string line;
  for (int k = 0; k <= 202 && std::getline(source, line); ++k) {
    if (k == 201) line.replace(line.find(',') + 1, line.find(',', line.find(',') + 1) - line.find(',') - 1, "x");
    log << line << "\n";
  }
  fs::create_directories(dir + "/log");
  std::ofstream(dir + "/log/sensors.csv") << log.str();
  o.sensors_csv = dir + "/log/sensors.csv";
  o.sensor_description = run_dir_ + "/sensors.yaml";
  o.skin_csv = "";
  o.stop = nullptr;
  try {
    RunOfflineEstimation(o);
    FAIL() << "a bad number was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 202"), std::string::npos) << e.what();
  }
  const std::string summary = ReadFile(o.output_dir + "/summary.txt");
  EXPECT_NE(summary.find("STOPPED: stopped by an error after line 201: "), std::string::npos) << summary;
  EXPECT_NE(summary.find("(200 rows read, 200 estimated, up to t = 0.199 s)"), std::string::npos) << summary;
  long rows = -1;  // the header, then one row per estimate
  std::ifstream estimates(o.output_dir + "/estimates.csv");
  for (std::string l; std::getline(estimates, l);) ++rows;
  EXPECT_EQ(rows, 200);
}

}  // namespace
}  // namespace forcesim::scenarios::offline