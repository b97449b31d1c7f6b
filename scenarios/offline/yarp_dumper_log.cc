#include "scenarios/offline/yarp_dumper_log.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "models/robot_config/data_files.h"
#include "models/robot_config/yaml_fields.h"
#include "scenarios/observers/recording/csv_writer.h"

namespace forcesim::scenarios {
namespace {

namespace fs = std::filesystem;

// One port's data.log: time stamps and, per line, its values.
struct Stream {
  std::string file;
  std::vector<double> time;
  std::vector<std::vector<double>> values;
  size_t next = 0;  // sample-and-hold cursor
};

Stream ReadDataLog(const std::string& log_dir, const std::string& folder, size_t min_values) {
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
    while (fields >> token) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || !std::isfinite(x))
        throw std::runtime_error(s.file + ": line " + std::to_string(number) + ": expected finite numbers, got '" +
                                 token + "'");
      v.push_back(x);
    }
    if (v.empty()) continue;
    if (v.size() < 2 + min_values)
      throw std::runtime_error(s.file + ": line " + std::to_string(number) +
                               ": expected a packet id, a time stamp and " + std::to_string(min_values) +
                               " values, got " + std::to_string(v.size()) + " numbers");
    if (!s.time.empty() && !(v[1] > s.time.back()))
      throw std::runtime_error(s.file + ": line " + std::to_string(number) +
                               ": time stamp: expected increasing time stamps");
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

std::string DefaultYarpMappingFile() { return ModelsDirectory() + "/icub/yarp_dumper.yaml"; }

YarpLogConversion ConvertYarpDumperLog(const std::string& log_dir, const std::string& mapping_file,
                                       const std::string& output_csv) {
  const YAML::Node root = LoadYamlFile(mapping_file, "a yarpdatadumper mapping (models/icub/yarp_dumper.yaml)");
  Fields f(root, mapping_file, "");
  // the rows: a uniform grid (period), or one stream's own stamps (clock)
  const double period = f.Has("period") ? f.Positive("period") : 0;
  const std::string clock = f.String("clock", "");
  if ((period > 0) == !clock.empty())
    f.Fail("period", "expected either period [s] (a uniform grid) or clock (a stream's stamps)");
  std::vector<std::string> columns{"time [s]"};
  struct Joints {
    Stream stream;
    std::vector<std::string> names;  // per value, "-" skipped
  };
  struct Ft {
    Stream stream;
    std::string sensor;
  };
  std::vector<Joints> joints;
  std::vector<Ft> fts;
  const YAML::Node ft_list = f.Node("ft");
  if (!ft_list || !ft_list.IsSequence()) f.Fail("ft", "expected a list of {folder, sensor}");
  std::vector<std::string> folders;
  for (size_t i = 0; i < ft_list.size(); ++i) {
    Fields e(ft_list[i], mapping_file, "ft[" + std::to_string(i) + "]");
    const std::string folder = e.String("folder");
    fts.push_back({ReadDataLog(log_dir, folder, 6), e.String("sensor")});
    folders.push_back(folder);
    e.RejectUnknown();
    for (const char* part : {"force", "torque"})
      for (const char* axis : {"x", "y", "z"})
        columns.push_back("ft." + fts.back().sensor + "." + part + "." + axis + (part[0] == 'f' ? " [N]" : " [N m]"));
  }
  Fields inertial(f.Node("inertial"), mapping_file, "inertial");
  Stream imu = ReadDataLog(log_dir, inertial.String("folder"), 9);
  const std::string gyro_unit = inertial.String("gyro_unit");
  if (gyro_unit != "deg/s" && gyro_unit != "rad/s")
    inertial.Fail("gyro_unit", "expected deg/s (icub-main from August 2011) or rad/s (before)");
  const double gyro_scale = gyro_unit == "deg/s" ? M_PI / 180 : 1.0;
  inertial.RejectUnknown();
  for (const char* q : {"angular_velocity", "linear_acceleration"})
    for (const char* axis : {"x", "y", "z"}) columns.push_back(std::string("imu.") + q + "." + axis);
  const YAML::Node joint_list = f.Node("joints");
  if (!joint_list || !joint_list.IsSequence()) f.Fail("joints", "expected a list of {folder, values}");
  for (size_t i = 0; i < joint_list.size(); ++i) {
    Fields e(joint_list[i], mapping_file, "joints[" + std::to_string(i) + "]");
    const std::string folder = e.String("folder");
    std::vector<std::string> names = e.StringList("values");
    joints.push_back({ReadDataLog(log_dir, folder, names.size()), names});
    folders.push_back(folder);
    e.RejectUnknown();
    for (const std::string& n : names)
      if (n != "-") columns.push_back("q." + n + " [rad]");
  }
  f.RejectUnknown();

  std::vector<double> stamps;
  if (period > 0) {  // from when every stream has data to when the first one ends
    double first = imu.time.front(), last = imu.time.back();
    for (const Ft& s : fts) first = std::max(first, s.stream.time.front()), last = std::min(last, s.stream.time.back());
    for (const Joints& j : joints)
      first = std::max(first, j.stream.time.front()), last = std::min(last, j.stream.time.back());
    for (long k = 0; first + k * period <= last + 1e-9; ++k) stamps.push_back(first + k * period);
  } else {
    const Stream* clock_stream = nullptr;
    for (size_t i = 0; i < fts.size(); ++i)
      if (folders[i] == clock) clock_stream = &fts[i].stream;
    for (size_t i = 0; i < joints.size(); ++i)
      if (folders[fts.size() + i] == clock) clock_stream = &joints[i].stream;
    if (!clock_stream) f.Fail("clock", "expected the folder of one of the ft or joints streams, got '" + clock + "'");
    stamps = clock_stream->time;
  }

  YarpLogConversion out;
  out.sensors_csv = output_csv;
  fs::create_directories(fs::path(output_csv).parent_path());
  CsvWriter csv(output_csv, columns);
  double start = 0;
  for (double t : stamps) {
    std::vector<const std::vector<double>*> ft_values, joint_values;
    bool all = true;
    for (Ft& s : fts) all &= (ft_values.emplace_back(Held(s.stream, t)) != nullptr);
    const std::vector<double>* imu_values = Held(imu, t);
    for (Joints& j : joints) all &= (joint_values.emplace_back(Held(j.stream, t)) != nullptr);
    if (!all || !imu_values) continue;
    if (out.rows == 0) start = t;
    csv.Add(t - start);
    for (const auto* v : ft_values)
      for (int k = 0; k < 6; ++k) csv.Add((*v)[k]);
    for (int k = 0; k < 3; ++k) csv.Add(gyro_scale * (*imu_values)[6 + k]);
    for (int k = 0; k < 3; ++k) csv.Add((*imu_values)[3 + k]);
    for (size_t j = 0; j < joints.size(); ++j)
      for (size_t k = 0; k < joints[j].names.size(); ++k)
        if (joints[j].names[k] != "-") csv.Add((*joint_values[j])[k] * M_PI / 180);
    csv.EndRow();
    ++out.rows;
  }
  if (out.rows < 2) throw std::runtime_error(mapping_file + ": fewer than two rows at which every stream has data");
  csv.Close();
  return out;
}

}  // namespace forcesim::scenarios
