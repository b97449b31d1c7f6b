// iCub's own logs: a simulated run written out the way yarpdatadumper writes the robot's ports
// (one folder per port, data.log lines "<packet id> <time stamp> <values>", joints in degrees in
// the boards' order, the gyro in deg/s, Euler angles and magnetometer around it) and read back
// through the shipped mapping gives the estimates of the run's own sensors.csv; a short line is
// a clear error.
#include "scenarios/offline/yarp_dumper_log.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "scenarios/offline/offline_estimation.h"
#include "tests/support/files.h"

namespace forcesim::scenarios::offline {
namespace {

namespace fs = std::filesystem;

// A CSV as columns by quantity name (header text after the quantity ignored), then rows.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  size_t Column(const std::string& quantity) const {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == quantity) return i;
    ADD_FAILURE() << "no column " << quantity;
    return 0;
  }
};
Table Read(const std::string& file) {
  Table t;
  recording::ReadCsvRows(file, [&](const std::vector<std::string>& f, long line) {
    if (line == 1) {
      for (const auto& h : f) t.names.push_back(recording::ColumnQuantity(h));
    } else {
      t.rows.push_back(f);
    }
  });
  return t;
}

// Writes the run's sensors.csv as yarpdatadumper folders laid out as the mapping says.
// jitter: each port's stamps off by up to this much [s], as a sender's clock gives them
void WriteDumperFolders(const std::string& sensors_csv, const std::string& mapping_file, const std::string& log_dir,
                        double jitter = 0) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> off(-jitter, jitter);
  const Table s = Read(sensors_csv);
  const YAML::Node mapping = YAML::LoadFile(mapping_file);
  auto open = [&](const std::string& folder) {
    fs::create_directories(fs::path(log_dir) / folder);
    return std::make_unique<std::ofstream>(fs::path(log_dir) / folder / "data.log");
  };
  std::map<std::string, std::unique_ptr<std::ofstream>> logs;
  for (const auto& ft : mapping["ft"]) logs[ft["folder"].as<std::string>()] = open(ft["folder"].as<std::string>());
  for (const auto& j : mapping["joints"]) logs[j["folder"].as<std::string>()] = open(j["folder"].as<std::string>());
  const std::string inertial = mapping["inertial"] ? mapping["inertial"]["folder"].as<std::string>() : "";
  if (!inertial.empty()) logs[inertial] = open(inertial);
  auto value = [&](const std::vector<std::string>& row, const std::string& q) { return std::stod(row[s.Column(q)]); };
  char number[40];
  auto put = [&](std::ofstream& out, double x) {
    std::snprintf(number, sizeof(number), " %.17g", x);
    out << number;
  };
  for (size_t r = 0; r < s.rows.size(); ++r) {
    const auto& row = s.rows[r];
    const double stamp = 1000.0 + std::stod(row[0]);  // the sender's clock, seconds
    auto start = [&](std::ofstream& out) {
      out << r;
      put(out, stamp + off(rng));
    };
    for (const auto& ft : mapping["ft"]) {
      std::ofstream& out = *logs[ft["folder"].as<std::string>()];
      start(out);
      for (const char* q : {"force.x", "force.y", "force.z", "torque.x", "torque.y", "torque.z"})
        put(out, value(row, "ft." + ft["sensor"].as<std::string>() + "." + q));
      out << "\n";
    }
    for (const auto& j : mapping["joints"]) {
      std::ofstream& out = *logs[j["folder"].as<std::string>()];
      start(out);
      for (const auto& name : j["values"])
        put(out, name.as<std::string>() == "-" ? 12.5 : value(row, "q." + name.as<std::string>()) * 180 / M_PI);
      out << "\n";
    }
    if (inertial.empty()) continue;
    std::ofstream& out = *logs[inertial];
    start(out);
    for (int k = 0; k < 3; ++k) put(out, 30.0 + k);  // Euler angles [deg], unused
    for (const char* a : {"x", "y", "z"}) put(out, value(row, std::string("imu.linear_acceleration.") + a));
    for (const char* a : {"x", "y", "z"}) put(out, value(row, std::string("imu.angular_velocity.") + a) * 180 / M_PI);
    for (int k = 0; k < 3; ++k) put(out, 0.4);  // magnetometer, unused
    out << "\n";
  }
}

TEST(YarpDumperLog, TheRunsPortsReadBackGiveTheRunsEstimates) {
  config::Scenario s =
      config::LoadScenarioFile(std::string(FORCESIM_SOURCE_DIR) + "/scenarios/yoga_realistic.yaml",
                               {{"duration", "1.5"}, {"noise", "ideal"}, {"estimator.period", "0.001"}});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir() + "run";
  options.plots = false;
  const std::string run = app::RunScenario(s, options).output_dir;
  const std::string log_dir = test_support::TestTempDir() + "yarp_log";
  WriteDumperFolders(run + "/sensors.csv", DefaultYarpMappingFile(), log_dir);
  // the shipped mapping with rows every 1 ms, the run's own rate
  std::string mapping = test_support::ReadFile(DefaultYarpMappingFile());
  const size_t period = mapping.find("period: 0.01 ");
  ASSERT_NE(period, std::string::npos);
  mapping.replace(period, 13, "period: 0.001 ");
  const std::string mapping_file = test_support::TestTempDir() + "mapping.yaml";
  std::ofstream(mapping_file) << mapping;

  const YarpLogConversion log =
      ConvertYarpDumperLog(log_dir, mapping_file, test_support::TestTempDir() + "converted/sensors.csv");
  EXPECT_EQ(log.rows, 1500);
  auto estimate = [&](const std::string& sensors_csv, const std::string& out) {
    OfflineOptions o;
    o.sensors_csv = sensors_csv;
    o.skin_csv = run + "/skin.csv";                // no contacts in this run; the same (empty) skin for both
    o.sensor_description = run + "/sensors.yaml";  // and the same sensors: the run's,
    o.imu_has_angular_acceleration = false;        // but iCub's inertial port has no angular acceleration
    o.output_dir = test_support::TestTempDir() + out;
    return Read(RunOfflineEstimation(o).estimates_csv);
  };
  const Table direct = estimate(run + "/sensors.csv", "direct"), through_yarp = estimate(log.sensors_csv, "yarp");
  ASSERT_EQ(direct.rows.size(), through_yarp.rows.size());
  ASSERT_EQ(direct.names, through_yarp.names);
  double worst = 0;
  for (size_t r = 0; r < direct.rows.size(); ++r)
    for (size_t c = 0; c < direct.names.size(); ++c) {
      char* end = nullptr;
      const double a = std::strtod(direct.rows[r][c].c_str(), &end);
      if (*end != '\0') continue;  // a label column
      worst = std::max(worst, std::abs(a - std::stod(through_yarp.rows[r][c])));
    }
  // only the degree and deg/s round trips differ (measured 2.2e-10). Ideal sensors: on quantised
  // encoders the adaptive windows meet exact ties with their threshold, which a 1e-16 round trip
  // can tip to another window in the first ticks.
  EXPECT_LT(worst, 1e-8);
}

// A log without an IMU (2.x robots' dumps often have none), its head's joints not logged but held
// by the mapping, one port resending a sample and sending one from the past: with kinematics from
// the fixed base it gives the estimates of the run's own sensors.csv with the same kinematics (to
// the degree round trip) where the head is where the mapping holds it, the two lines left out and
// counted, the held joints warned of as constant streams; without a fixed base it is refused,
// naming the mapping and what would do.
TEST(YarpDumperLog, WithoutAnImuTheFixedBaseKinematicsReplayTheRun) {
  config::Scenario s = config::DefaultScenario();
  s.duration = 1.0;
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir() + "run_no_imu";
  options.plots = false;
  const std::string run = app::RunScenario(s, options).output_dir;
  std::string mapping = test_support::ReadFile(DefaultYarpMappingFile());
  for (const char* line :
       {"inertial: {folder: inertial, gyro_unit: deg/s}\n",
        "  - {folder: head_state, values: [neck_pitch, neck_roll, neck_yaw, \"-\", \"-\", \"-\"]}\n"}) {
    const size_t at = mapping.find(line);
    ASSERT_NE(at, std::string::npos) << line;
    mapping.erase(at, std::string(line).size());
  }
  mapping.replace(mapping.find("period: 0.01 "), 13, "period: 0.001 ");
  mapping += "constants: {neck_pitch: 0.1, neck_roll: 0, neck_yaw: 0}\n";
  const std::string mapping_file = test_support::TestTempDir() + "mapping_no_imu.yaml";
  std::ofstream(mapping_file) << mapping;
  const std::string log_dir = test_support::TestTempDir() + "yarp_log_no_imu";
  WriteDumperFolders(run + "/sensors.csv", mapping_file, log_dir);
  {  // a port that resends a sample (same stamp) and one from the past with other values
    const std::string port = log_dir + "/left_arm_analog/data.log";
    std::istringstream lines(test_support::ReadFile(port));
    std::ostringstream edited;
    std::string line;
    for (int n = 0; std::getline(lines, line); ++n) {
      edited << line << "\n";
      if (n == 10)
        edited << line << "\n"
               << "11 1000.0005 99 99 99 99 99 99\n";
    }
    std::ofstream(port) << edited.str();
  }
  const YarpLogConversion log = ConvertYarpDumperLog(log_dir, mapping_file, log_dir + "/out/sensors.csv");
  ASSERT_EQ(log.skipped_stamps.size(), 1u);
  EXPECT_EQ(log.skipped_stamps[0].second, 2);  // both left out, the first sample at each stamp kept
  EXPECT_NE(log.skipped_stamps[0].first.find("left_arm_analog"), std::string::npos);
  EXPECT_FALSE(log.has_imu);
  EXPECT_EQ(log.constants, (std::vector<std::string>{"neck_pitch", "neck_roll", "neck_yaw"}));
  const Table converted = Read(log.sensors_csv);
  for (const auto& row : converted.rows) {
    ASSERT_EQ(std::stod(row[converted.Column("q.neck_pitch")]), 0.1);
    ASSERT_EQ(std::stod(row[converted.Column("imu.linear_acceleration.z")]), 0.0);
  }
  try {
    CheckKinematicSource(log, false);
    FAIL() << "a log without an IMU was accepted for IMU kinematics";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(mapping_file + ": inertial: absent"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--base-link"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(CheckKinematicSource(log, true));
  // the run's own log with the head where the mapping holds it, fixed-base kinematics for both
  std::string direct_csv = test_support::ReadFile(run + "/sensors.csv");
  const Table original = Read(run + "/sensors.csv");
  std::ofstream held(test_support::TestTempDir() + "held.csv");
  held << direct_csv.substr(0, direct_csv.find('\n') + 1);
  for (auto row : original.rows) {
    row[original.Column("q.neck_pitch")] = "0.1";
    row[original.Column("q.neck_roll")] = row[original.Column("q.neck_yaw")] = "0";
    for (size_t c = 0; c < row.size(); ++c) held << (c ? "," : "") << row[c];
    held << "\n";
  }
  held.close();
  auto estimate = [&](const std::string& sensors_csv, const std::string& out) {
    OfflineOptions o;
    o.sensors_csv = sensors_csv;
    o.skin_csv = run + "/skin.csv";
    o.sensor_description = run + "/sensors.yaml";
    o.fixed_base_kinematics = true;
    o.imu_has_angular_acceleration = false;  // iCub's ports have none (and here no IMU at all)
    o.output_dir = test_support::TestTempDir() + out;
    o.plots = false;
    const OfflineSummary summary = RunOfflineEstimation(o);
    // the held joints are named as constant streams; the IMU, unused here, is not
    EXPECT_NE(summary.table.find("warning: q.neck_pitch is constant over the log (0.1)"), std::string::npos)
        << summary.table;
    EXPECT_EQ(summary.table.find("warning: imu."), std::string::npos) << summary.table;
    return Read(summary.estimates_csv);
  };
  const Table direct = estimate(test_support::TestTempDir() + "held.csv", "held"),
              through_yarp = estimate(log.sensors_csv, "yarp_no_imu");
  ASSERT_EQ(direct.rows.size(), through_yarp.rows.size());
  double worst = 0, largest = 0;
  for (size_t c = 0; c < direct.names.size(); ++c) {
    if (direct.names[c].rfind("tau_hat.", 0) != 0) continue;
    const size_t d = through_yarp.Column(direct.names[c]);
    for (size_t r = 0; r < direct.rows.size(); ++r) {
      const double a = std::stod(direct.rows[r][c]), b = std::stod(through_yarp.rows[r][d]);
      worst = std::max(worst, std::abs(a - b));
      largest = std::max(largest, std::abs(a));
    }
  }
  EXPECT_LT(worst, 1e-8) << "N m";
  EXPECT_GT(largest, 1.0) << "N m";  // the torques are not trivial
}

// Stamps that jitter by +-0.3 ms, as a sender's clock gives them: the shipped mapping lays the
// rows on its 10 ms grid, which the offline estimator takes.
TEST(YarpDumperLog, JitteredStampsAreLaidOnTheMappingsGrid) {
  config::Scenario s = config::LoadScenarioFile(std::string(FORCESIM_SOURCE_DIR) + "/scenarios/yoga_realistic.yaml",
                                                {{"duration", "1.0"}, {"noise", "ideal"}});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir() + "run";
  options.plots = false;
  const std::string run = app::RunScenario(s, options).output_dir;
  const std::string log_dir = test_support::TestTempDir() + "jittered";
  WriteDumperFolders(run + "/sensors.csv", DefaultYarpMappingFile(), log_dir, 3e-4);
  const YarpLogConversion log = ConvertYarpDumperLog(log_dir, DefaultYarpMappingFile(), log_dir + "/out/sensors.csv");
  EXPECT_NEAR(log.rows, 100, 1);  // 1 s every 10 ms
  OfflineOptions o;
  o.sensors_csv = log.sensors_csv;
  o.output_dir = log_dir + "/offline";
  EXPECT_NO_THROW(RunOfflineEstimation(o));
}

TEST(YarpDumperLog, AShortLineNamesTheFileAndLine) {
  const std::string dir = test_support::TestTempDir() + "short";
  fs::create_directories(fs::path(dir) / "left_arm_analog");
  std::ofstream(fs::path(dir) / "left_arm_analog" / "data.log") << "0 1000.0 1 2 3 4 5 6\n1 1000.001 1 2 3\n";
  try {
    ConvertYarpDumperLog(dir, DefaultYarpMappingFile(), dir + "/out/sensors.csv");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("left_arm_analog/data.log: line 2"), std::string::npos) << what;
    EXPECT_NE(what.find("6 values"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace forcesim::scenarios::offline