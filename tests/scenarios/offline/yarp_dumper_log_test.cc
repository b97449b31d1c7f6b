// iCub's own logs: a simulated run written out the way yarpdatadumper writes the robot's ports
// (one folder per port, data.log lines "<packet id> <time stamp> <values>", joints in degrees in
// the boards' order, the gyro in deg/s, Euler angles and magnetometer around it) and read back
// through the shipped mapping gives the estimates of the run's own sensors.csv; a short line is
// a clear error.
#include "scenarios/offline/yarp_dumper_log.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "scenarios/app/command_line.h"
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

// Writes the run's sensors.csv as yarpdatadumper folders laid out as the mapping says: state:o
// ports as numbers, stateExt:o ports as tagged jointData bottles (positions [deg] first, the
// run's true joint torques from truth_csv seventh, if given; zeros else).
// jitter: each port's stamps off by up to this much [s], as a sender's clock gives them
void WriteDumperFolders(const std::string& sensors_csv, const std::string& mapping_file, const std::string& log_dir,
                        double jitter = 0, const std::string& truth_csv = "") {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> off(-jitter, jitter);
  const Table s = Read(sensors_csv);
  const Table truth = truth_csv.empty() ? Table{} : Read(truth_csv);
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
      const bool joint_data = j["format"] && j["format"].as<std::string>() == "stateExt";
      if (joint_data) out << " (";
      for (const auto& name : j["values"])
        put(out, name.as<std::string>() == "-" ? 12.5 : value(row, "q." + name.as<std::string>()) * 180 / M_PI);
      if (joint_data) {
        out << ") [ok]";
        for (int vector = 1; vector < 11; ++vector) {  // velocities ... interaction modes
          out << " (";
          for (const auto& name : j["values"])
            put(out, vector == 6 && !truth.rows.empty() && name.as<std::string>() != "-"
                         ? std::stod(truth.rows[r][truth.Column("tau." + name.as<std::string>())])
                         : 0.0);
          out << ") [ok]";
        }
      }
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

// The real log, simulated: iCubGenova02 standing on its left foot
// (scenarios/icub_genova02_one_foot.yaml) dumped as in 2016: its six analog:o F/T ports, every
// part's stateExt:o bottles (tagged, with the run's true joint torques as the boards' own), no
// inertial port. One command (offline, the shipped 2.x mapping, kinematics from the standing sole)
// gives the joint torques the run's estimator computed from the simulator's exact kinematics,
// and grades them against the logged torques.
TEST(YarpDumperLog, AnIcubGenova02OnOneFootWithoutAnImuReplaysInOneCommand) {
  config::Scenario s =
      config::LoadScenarioFile(std::string(FORCESIM_SOURCE_DIR) + "/scenarios/icub_genova02_one_foot.yaml", {});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir() + "run_one_foot";
  options.plots = false;
  const std::string run = app::RunScenario(s, options).output_dir;
  const std::string shipped = std::string(FORCESIM_SOURCE_DIR) + "/models/icub_genova02/yarp_dumper.yaml";
  std::string mapping = test_support::ReadFile(shipped);
  ASSERT_EQ(mapping.find("inertial:"), std::string::npos);               // the 2.x mapping has no IMU
  mapping.replace(mapping.find("period: 0.01 "), 13, "period: 0.001 ");  // the run's own rate
  const std::string mapping_file = test_support::TestTempDir() + "mapping_2x.yaml";
  std::ofstream(mapping_file) << mapping;
  const std::string log_dir = test_support::TestTempDir() + "dump_2016";
  WriteDumperFolders(run + "/sensors.csv", mapping_file, log_dir, 0, run + "/truth.csv");
  EXPECT_NE(test_support::ReadFile(log_dir + "/left_leg_stateExt/data.log").find(") [ok] ("), std::string::npos);

  const std::string out = test_support::TestTempDir() + "replay_2016";
  std::vector<std::string> words = {"icub_forcesim_run",
                                    "offline",
                                    log_dir,
                                    "--yarp-mapping",
                                    mapping_file,
                                    "--robot",
                                    std::string(FORCESIM_SOURCE_DIR) + "/models/icub_genova02/robot.yaml",
                                    "--base-link",
                                    "l_sole",
                                    "--encoder-ticks",
                                    "0",
                                    "--reference-prefix",
                                    "tau_log.",
                                    "--no-plots",
                                    "-o",
                                    out};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  std::atomic<bool> stop{false};
  ASSERT_EQ(app::RunCommandLine(static_cast<int>(argv.size()), argv.data(), stop), 0);

  const Table online = Read(run + "/estimates.csv"), replay = Read(out + "/offline/estimates.csv");
  ASSERT_EQ(online.rows.size(), replay.rows.size());
  // Largest |online - replay| and the RMS over the torques of joints whose name starts with
  // `prefix`, over rows from t0 [s]; the largest |online| beside.
  struct Agreement {
    double worst = 0, rms = 0, largest = 0;
  };
  auto agreement = [&](const std::string& prefix, double t0) {
    Agreement g;
    long n = 0;
    for (size_t c = 0; c < online.names.size(); ++c) {
      if (online.names[c].rfind("tau_hat." + prefix, 0) != 0) continue;
      const size_t d = replay.Column(online.names[c]);
      for (size_t r = 0; r < online.rows.size(); ++r) {
        if (std::stod(online.rows[r][0]) < t0) continue;
        const double a = std::stod(online.rows[r][c]), e = a - std::stod(replay.rows[r][d]);
        g.worst = std::max(g.worst, std::abs(e)), g.largest = std::max(g.largest, std::abs(a));
        g.rms += e * e, ++n;
      }
    }
    g.rms = std::sqrt(g.rms / std::max(n, 1L));
    return g;
  };
  // From 0.5 s (the keyframe's settling over), the encoders differentiated offline against the
  // simulator's exact derivatives online. The standing leg: measured 0.022 N m at worst.
  for (const char* leg_joint : {"l_hip", "l_knee", "l_ankle"}) {
    const Agreement leg = agreement(leg_joint, 0.5);
    EXPECT_LT(leg.worst, 0.05) << leg_joint << " [N m]";
    EXPECT_GT(leg.largest, 0.5) << leg_joint << " [N m]: the torques are not trivial";
  }
  // Every joint on one foot (from 5 s): measured 0.088 N m at worst (torso roll).
  EXPECT_LT(agreement("", 5.0).worst, 0.15) << "N m";
  // Every joint over the log: RMS measured 0.03 N m; the worst, 2.1 N m on the torso's roll, is
  // at the right foot's lift-off (3.9 s), which the differentiated encoders lag.
  EXPECT_LT(agreement("", 0.5).rms, 0.05) << "N m";
  const std::string summary = test_support::ReadFile(out + "/offline/summary.txt");
  EXPECT_NE(summary.find("kinematics from the fixed link l_sole"), std::string::npos) << summary;
  EXPECT_NE(summary.find("time 0 is the log's time stamp 1000.000000 s"), std::string::npos) << summary;
  for (const char* joint : {"l_hip_roll", "l_knee", "l_ankle_roll", "r_hip_pitch", "l_shoulder_pitch"}) {
    const size_t at = summary.find("\n" + std::string(joint) + " ");
    ASSERT_NE(at, std::string::npos) << joint << "\n" << summary;
    std::istringstream row(summary.substr(at + 1));
    std::string name;
    double rms = 0, correlation = 0;
    row >> name >> rms >> correlation;
    EXPECT_GT(correlation, 0.99) << joint;  // the estimate follows the logged (true) torque
    EXPECT_LT(rms, 0.5) << joint << " [N m]";
  }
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

// Ports at different rates, as a robot's are: an F/T port every 1 ms, a stateExt:o port every
// 4 ms (one of its lines flagged [fail] by the board), rows every 2 ms. Each row holds each
// port's latest sample at or before it; the flagged line is left out and counted; a malformed
// bottle names the file and line.
TEST(YarpDumperLog, PortsAtDifferentRatesAreHeldOnTheGrid) {
  const std::string dir = test_support::TestTempDir() + "rates";
  for (const char* folder : {"ft", "leg"}) fs::create_directories(fs::path(dir) / folder);
  std::ofstream ft(fs::path(dir) / "ft" / "data.log"), leg(fs::path(dir) / "leg" / "data.log");
  for (int k = 0; k <= 40; ++k) ft << k << " " << 100.0 + 0.001 * k << " " << k << " 0 0 0 0 0\n";
  for (int k = 0; k <= 10; ++k) {
    const std::string tag = k == 5 ? "fail" : "ok";  // the sample at 100.020 s
    leg << k << " " << 100.0 + 0.004 * k << " (" << 10 * k << " 0) [" << tag << "]";
    for (int v = 1; v < 11; ++v) leg << " (" << (v == 6 ? std::to_string(k) + " 0" : "0 0") << ") [ok]";
    leg << "\n";
  }
  ft.close(), leg.close();
  const std::string mapping = dir + "/mapping.yaml";
  std::ofstream(mapping) << "period: 0.002\nft: [{folder: ft, sensor: l_arm_ft}]\n"
                            "joints: [{folder: leg, format: stateExt, torques: true, values: [l_knee, \"-\"]}]\n";
  const YarpLogConversion log = ConvertYarpDumperLog(dir, mapping, dir + "/out/sensors.csv");
  EXPECT_EQ(log.rows, 21);  // 100.000 to 100.040 s every 2 ms
  EXPECT_DOUBLE_EQ(log.start_stamp, 100.0);
  ASSERT_EQ(log.invalid_samples.size(), 1u);
  EXPECT_EQ(log.invalid_samples[0].second, 1);
  const Table t = Read(log.sensors_csv);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const int ms = static_cast<int>(std::lround(std::stod(t.rows[r][0]) * 1000));
    EXPECT_EQ(ms, 2 * static_cast<int>(r));
    EXPECT_EQ(std::stod(t.rows[r][t.Column("ft.l_arm_ft.force.x")]), ms) << ms;  // the 1 ms port: its own
    int k = ms / 4;                                                              // the 4 ms port: its latest
    if (k == 5) k = 4;                                                           // ... valid sample
    EXPECT_NEAR(std::stod(t.rows[r][t.Column("q.l_knee")]), 10 * k * M_PI / 180, 1e-12) << ms;
    EXPECT_EQ(std::stod(t.rows[r][t.Column("tau_log.l_knee")]), k) << ms;
  }
  std::ofstream(fs::path(dir) / "leg" / "data.log", std::ios::app) << "11 100.044 (1 2) [ok] (3 4\n";
  try {
    ConvertYarpDumperLog(dir, mapping, dir + "/out/sensors.csv");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("leg/data.log: line 12: a '(' without its ')'"), std::string::npos)
        << e.what();
  }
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