#include "scenarios/offline/yarp_dumper_log.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "models/robot_config/data_files.h"
#include "models/robot_config/input_error.h"
#include "models/robot_config/yaml_fields.h"
#include "scenarios/observers/recording/csv_writer.h"
#include "scenarios/offline/yarp_joint_data.h"

namespace forcesim::scenarios::offline {
namespace {

namespace fs = std::filesystem;

// One port's data.log: time stamps and, per line, its values.
struct Stream {
  std::string file;
  std::vector<double> time;
  std::vector<std::vector<double>> values;
  size_t next = 0;   // sample-and-hold cursor
  long skipped = 0;  // lines whose stamp repeats or goes back (a sender's restart, a port's resend)
  long invalid = 0;  // stateExt:o lines whose board flags a vector read as [fail]
};

// How a port's lines hold their values: numbers (state:o, analog:o, inertial), or a stateExt:o
// jointData bottle (yarp_joint_data.h) whose joint positions, then torques if asked, are read.
struct PortFormat {
  bool joint_data = false;
  bool torques = false;
};

[[noreturn]] void FailLine(const Stream& s, long number, const std::string& what) {
  throw std::runtime_error(s.file + ": line " + std::to_string(number) + ": " + what);
}

// A number of the line; the packet id and the stamp finite, a sensor's value NaN or infinite
// too (a fault of the sensor, flagged by the estimator's input checks, not bad input).
double ParseValue(const Stream& s, long number, const std::string& token, bool sensor_value) {
  char* end = nullptr;
  const double x = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || (!sensor_value && !std::isfinite(x)))
    FailLine(s, number,
             std::string("expected ") + (sensor_value ? "numbers" : "finite numbers") + ", got '" + token + "'");
  return x;
}

// The values of a stateExt:o line (after id and stamp), or none when the board flags them invalid.
bool JointDataValues(Stream& s, long number, const std::string& rest, size_t min_values, bool torques,
                     std::vector<double>& v) {
  JointDataSample j;
  try {
    j = ParseJointData(rest);
  } catch (const std::exception& e) {
    FailLine(s, number, e.what());
  }
  if (j.joint_position.size() < min_values || (torques && j.torque.size() < min_values))
    FailLine(s, number,
             "expected " + std::to_string(min_values) + " joint positions" + (torques ? " and torques" : "") +
                 ", got " + std::to_string(j.joint_position.size()) +
                 (torques ? " and " + std::to_string(j.torque.size()) : ""));
  if (!j.joint_position_valid || (torques && !j.torque_valid)) return ++s.invalid, false;
  v.insert(v.end(), j.joint_position.begin(), j.joint_position.begin() + min_values);
  if (torques) v.insert(v.end(), j.torque.begin(), j.torque.begin() + min_values);
  return true;
}

Stream ReadDataLog(const std::string& log_dir, const std::string& folder, size_t min_values, PortFormat format = {}) {
  Stream s;
  s.file = (fs::path(log_dir) / folder / "data.log").string();
  std::ifstream in(s.file);
  if (!in) throw std::runtime_error(s.file + ": cannot be read (no such port folder or data.log)");
  std::string line;
  long number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    std::vector<double> v;
    std::string token;
    while ((!format.joint_data || v.size() < 2) && fields >> token)
      v.push_back(ParseValue(s, number, token, v.size() >= 2));
    if (v.empty()) continue;
    if (format.joint_data) {
      if (v.size() < 2) FailLine(s, number, "expected a packet id, a time stamp and a jointData bottle");
      std::string rest;
      std::getline(fields, rest);
      if (!JointDataValues(s, number, rest, min_values, format.torques, v)) continue;
    } else if (v.size() < 2 + min_values) {
      FailLine(s, number,
               "expected a packet id, a time stamp and " + std::to_string(min_values) + " values, got " +
                   std::to_string(v.size()) + " numbers");
    }
    if (!s.time.empty() && !(v[1] > s.time.back())) {  // kept: the first sample at each stamp
      ++s.skipped;
      continue;
    }
    s.time.push_back(v[1]);
    s.values.emplace_back(v.begin() + 2, v.end());
  }
  if (s.time.empty()) throw std::runtime_error(s.file + ": expected at least one line");
  return s;
}

// The latest sample at or before t, or null before the first.
const std::vector<double>* Held(Stream& s, double t) {
  while (s.next < s.time.size() && s.time[s.next] <= t + 1e-9) ++s.next;
  return s.next == 0 ? nullptr : &s.values[s.next - 1];
}

}  // namespace

std::string DefaultYarpMappingFile() { return robot::ModelsDirectory() + "/icub/yarp_dumper.yaml"; }

namespace {

// The streams a mapping names, read, and the columns of the sensors.csv they become.
struct YarpLog {
  struct Joints {
    Stream stream;
    std::vector<std::string> names;  // per value, "-" skipped
    bool torques = false;            // stateExt:o: the board's torques follow the positions in values
  };
  struct Ft {
    Stream stream;
    std::string sensor;
  };
  double period = 0;  // [s], or 0: the rows are the clock stream's stamps
  std::string clock;
  std::vector<Ft> fts;
  bool has_imu = false;
  Stream imu;
  double gyro_scale = 1;  // to rad/s
  std::vector<Joints> joints;
  std::vector<std::pair<std::string, double>> constants;  // joint, angle [rad]
  std::vector<std::string> folders;                       // of fts, then joints
  std::vector<std::string> columns{"time [s]"};
};

void ReadFtStreams(robot::Fields& f, const std::string& mapping_file, const std::string& log_dir, YarpLog& log) {
  const YAML::Node ft_list = f.Node("ft");
  if (!ft_list || !ft_list.IsSequence()) f.Fail("ft", "expected a list of {folder, sensor}");
  for (size_t i = 0; i < ft_list.size(); ++i) {
    robot::Fields e(ft_list[i], mapping_file, "ft[" + std::to_string(i) + "]");
    const std::string folder = e.String("folder");
    log.fts.push_back({ReadDataLog(log_dir, folder, 6), e.String("sensor")});
    log.folders.push_back(folder);
    e.RejectUnknown();
    for (const char* part : {"force", "torque"})
      for (const char* axis : {"x", "y", "z"})
        log.columns.push_back("ft." + log.fts.back().sensor + "." + part + "." + axis +
                              (part[0] == 'f' ? " [N]" : " [N m]"));
  }
}

void ReadImuStream(robot::Fields& f, const std::string& mapping_file, const std::string& log_dir, YarpLog& log) {
  for (const char* q : {"angular_velocity", "linear_acceleration"})
    for (const char* axis : {"x", "y", "z"}) log.columns.push_back(std::string("imu.") + q + "." + axis);
  if (!f.Has("inertial")) return;  // no IMU: zeros, and kinematics from a fixed link only
  log.has_imu = true;
  robot::Fields inertial(f.Node("inertial"), mapping_file, "inertial");
  log.imu = ReadDataLog(log_dir, inertial.String("folder"), 9);
  const std::string gyro_unit = inertial.String("gyro_unit");
  if (gyro_unit != "deg/s" && gyro_unit != "rad/s")
    inertial.Fail("gyro_unit", "expected deg/s (icub-main from August 2011) or rad/s (before)");
  log.gyro_scale = gyro_unit == "deg/s" ? M_PI / 180 : 1.0;
  inertial.RejectUnknown();
}

// constants: {joint: angle [rad]}, joints the log lacks, held; after the logged joints.
void ReadConstantJoints(robot::Fields& f, YarpLog& log) {
  if (!f.Has("constants")) return;
  const YAML::Node constants = f.Node("constants");
  if (!constants.IsMap()) f.Fail("constants", "expected a map: joint -> angle [rad]");
  robot::Fields c(constants, f.file(), "constants");
  for (const auto& kv : constants) {
    const std::string joint = kv.first.as<std::string>();
    log.constants.emplace_back(joint, c.Number(joint));
    log.columns.push_back("q." + joint + " [rad]");
  }
}

void ReadJointStreams(robot::Fields& f, const std::string& mapping_file, const std::string& log_dir, YarpLog& log) {
  const YAML::Node joint_list = f.Node("joints");
  if (!joint_list || !joint_list.IsSequence()) f.Fail("joints", "expected a list of {folder, values}");
  for (size_t i = 0; i < joint_list.size(); ++i) {
    robot::Fields e(joint_list[i], mapping_file, "joints[" + std::to_string(i) + "]");
    const std::string folder = e.String("folder");
    std::vector<std::string> names = e.StringList("values");
    const std::string format = e.String("format", "state");
    if (format != "state" && format != "stateExt")
      e.Fail("format", "expected state (state:o, the values as numbers) or stateExt (stateExt:o jointData bottles)");
    PortFormat port{format == "stateExt", e.Boolean("torques", false)};
    if (port.torques && !port.joint_data) e.Fail("torques", "expected only with format: stateExt");
    log.joints.push_back({ReadDataLog(log_dir, folder, names.size(), port), names, port.torques});
    log.folders.push_back(folder);
    e.RejectUnknown();
    for (const std::string& n : names)
      if (n != "-") log.columns.push_back("q." + n + " [rad]");
  }
}

// The boards' own joint torques, after every joint and constant: tau_log.<joint> [N m].
void AddLoggedTorqueColumns(YarpLog& log) {
  for (const YarpLog::Joints& j : log.joints)
    for (const std::string& n : j.names)
      if (j.torques && n != "-") log.columns.push_back("tau_log." + n + " [N m]");
}

// The rows' times: a uniform grid from when every stream has data to when the first one ends, or
// the clock stream's own stamps.
std::vector<double> RowTimes(const YarpLog& log, robot::Fields& f) {
  std::vector<double> stamps;
  if (log.period > 0) {
    double first = -std::numeric_limits<double>::infinity(), last = std::numeric_limits<double>::infinity();
    if (log.has_imu) first = log.imu.time.front(), last = log.imu.time.back();
    for (const YarpLog::Ft& s : log.fts)
      first = std::max(first, s.stream.time.front()), last = std::min(last, s.stream.time.back());
    for (const YarpLog::Joints& j : log.joints)
      first = std::max(first, j.stream.time.front()), last = std::min(last, j.stream.time.back());
    for (long k = 0; first + k * log.period <= last + 1e-9; ++k) stamps.push_back(first + k * log.period);
    return stamps;
  }
  const Stream* clock_stream = nullptr;
  for (size_t i = 0; i < log.fts.size(); ++i)
    if (log.folders[i] == log.clock) clock_stream = &log.fts[i].stream;
  for (size_t i = 0; i < log.joints.size(); ++i)
    if (log.folders[log.fts.size() + i] == log.clock) clock_stream = &log.joints[i].stream;
  if (!clock_stream) f.Fail("clock", "expected the folder of one of the ft or joints streams, got '" + log.clock + "'");
  return clock_stream->time;
}

// One row per time at which every stream has data, time counted from the first; returns the rows.
long WriteRows(YarpLog& log, const std::vector<double>& stamps, recording::CsvWriter& csv, double& start) {
  long rows = 0;
  for (double t : stamps) {
    std::vector<const std::vector<double>*> ft_values, joint_values;
    bool all = true;
    for (YarpLog::Ft& s : log.fts) all &= (ft_values.emplace_back(Held(s.stream, t)) != nullptr);
    const std::vector<double>* imu_values = log.has_imu ? Held(log.imu, t) : nullptr;
    for (YarpLog::Joints& j : log.joints) all &= (joint_values.emplace_back(Held(j.stream, t)) != nullptr);
    if (!all || (log.has_imu && !imu_values)) continue;
    if (rows == 0) start = t;
    csv.Add(t - start);
    for (const auto* v : ft_values)
      for (int k = 0; k < 6; ++k) csv.Add((*v)[k]);
    for (int k = 0; k < 3; ++k) csv.Add(imu_values ? log.gyro_scale * (*imu_values)[6 + k] : 0.0);
    for (int k = 0; k < 3; ++k) csv.Add(imu_values ? (*imu_values)[3 + k] : 0.0);
    for (size_t j = 0; j < log.joints.size(); ++j)
      for (size_t k = 0; k < log.joints[j].names.size(); ++k)
        if (log.joints[j].names[k] != "-") csv.Add((*joint_values[j])[k] * M_PI / 180);
    for (const auto& [joint, angle] : log.constants) csv.Add(angle);
    for (size_t j = 0; j < log.joints.size(); ++j) {
      const size_t n = log.joints[j].names.size();
      for (size_t k = 0; k < n && log.joints[j].torques; ++k)
        if (log.joints[j].names[k] != "-") csv.Add((*joint_values[j])[n + k]);
    }
    csv.EndRow();
    ++rows;
  }
  return rows;
}

}  // namespace

YarpLogConversion ConvertYarpDumperLog(const std::string& log_dir, const std::string& mapping_file,
                                       const std::string& output_csv) {
  const YAML::Node root = robot::LoadYamlFile(mapping_file, "a yarpdatadumper mapping (models/icub/yarp_dumper.yaml)");
  robot::Fields f(root, mapping_file, "");
  YarpLog log;
  // the rows: a uniform grid (period), or one stream's own stamps (clock)
  log.period = f.Has("period") ? f.Positive("period") : 0;
  log.clock = f.String("clock", "");
  if ((log.period > 0) == !log.clock.empty())
    f.Fail("period", "expected either period [s] (a uniform grid) or clock (a stream's stamps)");
  ReadFtStreams(f, mapping_file, log_dir, log);
  ReadImuStream(f, mapping_file, log_dir, log);
  ReadJointStreams(f, mapping_file, log_dir, log);
  ReadConstantJoints(f, log);
  AddLoggedTorqueColumns(log);
  f.RejectUnknown();
  const std::vector<double> stamps = RowTimes(log, f);
  YarpLogConversion out;
  out.sensors_csv = output_csv;
  out.mapping_file = mapping_file;
  out.has_imu = log.has_imu;
  for (const auto& [joint, angle] : log.constants) out.constants.push_back(joint);
  auto count = [&](const Stream& stream) {
    if (stream.skipped) out.skipped_stamps.emplace_back(stream.file, stream.skipped);
    if (stream.invalid) out.invalid_samples.emplace_back(stream.file, stream.invalid);
  };
  for (const YarpLog::Ft& ft : log.fts) count(ft.stream);
  if (log.has_imu) count(log.imu);
  for (const YarpLog::Joints& j : log.joints) count(j.stream);
  fs::create_directories(fs::path(output_csv).parent_path());
  recording::CsvWriter csv(output_csv, log.columns);
  out.rows = WriteRows(log, stamps, csv, out.start_stamp);
  if (out.rows < 2) throw std::runtime_error(mapping_file + ": fewer than two rows at which every stream has data");
  csv.Close();
  return out;
}

void CheckKinematicSource(const YarpLogConversion& log, bool fixed_base) {
  if (log.has_imu || fixed_base) return;
  throw robot::InputError(log.mapping_file +
                          ": inertial: absent, so the log has no IMU; expected an inertial stream, or kinematics "
                          "from a link assumed fixed (--base-link LINK, or --fixed-base for the configuration's "
                          "base_link)");
}

}  // namespace forcesim::scenarios::offline