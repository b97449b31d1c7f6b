#include "scenarios/config/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "estimator/robot_description.h"
#include "models/robot_config/data_files.h"
#include "models/robot_config/yaml_fields.h"
#include "scenarios/config/default_scenario_text.h"
#include "scenarios/config/scenario_schema.h"
#include "sim/files.h"
#include "sim/robot_layout.h"

namespace forcesim::scenarios::config {
namespace {

namespace fs = std::filesystem;

// A per-axis figure >= 0 given as one number (all axes) or as [x, y, z].
Eigen::Vector3d PerAxisNonNegative(robot::Fields& f, const std::string& key, const Eigen::Vector3d& fallback) {
  if (!f.Has(key)) return f.Vector3(key, fallback);
  const Eigen::Vector3d v = f.Node(key).IsSequence() ? f.Vector3(key) : Eigen::Vector3d::Constant(f.Number(key));
  if (!(v.array() >= 0).all()) f.Fail(key, "expected a number >= 0 or a list of three [x, y, z]");
  return v;
}

void ReadVectorNoise(robot::Fields& f, const std::string& prefix, sim::VectorChannelNoise& noise) {
  noise.sigma = PerAxisNonNegative(f, prefix + "_sigma", noise.sigma);
  noise.offset = f.Vector3(prefix + "_offset", noise.offset);
  noise.offset_sigma = PerAxisNonNegative(f, prefix + "_offset_sigma", noise.offset_sigma);
  noise.drift_rate_sigma = PerAxisNonNegative(f, prefix + "_drift_rate_sigma", noise.drift_rate_sigma);
}

sim::SensorNoiseSettings ReadNoise(robot::Fields& parent, const std::string& file, std::string& preset_name) {
  const YAML::Node node = parent.Node("noise");
  auto preset = [&](const std::string& name, const std::string& field) {
    if (name == "ideal") return sim::SensorNoiseSettings::Ideal();
    if (name == "realistic" || name == "icub_2010") return sim::SensorNoiseSettings::Realistic();
    if (name == "fine") return sim::SensorNoiseSettings::Fine();
    throw robot::InputError(file + ": " + field + ": expected ideal, realistic (= icub_2010) or fine, got '" + name +
                            "'");
  };
  if (!node) {
    preset_name = "ideal";
    return sim::SensorNoiseSettings::Ideal();
  }
  if (node.IsScalar()) {
    preset_name = node.as<std::string>();
    return preset(preset_name, "noise");
  }
  robot::Fields f(parent, node, "noise");
  preset_name = f.String("preset", "ideal");
  sim::SensorNoiseSettings s = preset(preset_name, "noise.preset");
  if (f.Has("seed")) {
    const YAML::Node seed = f.Node("seed");
    try {
      const std::string text = seed.as<std::string>();
      if (text.empty() || text[0] == '-') throw YAML::BadConversion(seed.Mark());
      s.seed = seed.as<uint64_t>();
    } catch (const YAML::BadConversion&) {
      f.Fail("seed",
             "expected an integer from 0 to 18446744073709551615 (2^64 - 1), got " + robot::DescribeYamlValue(seed));
    }
  }
  if (f.Has("ft")) {
    robot::Fields ft(f, f.Node("ft"), "noise.ft");
    ReadVectorNoise(ft, "force", s.ft.force);
    ReadVectorNoise(ft, "torque", s.ft.torque);
    s.ft.bits = ft.Integer("bits", s.ft.bits);
    if (s.ft.bits < 0 || s.ft.bits > 32) ft.Fail("bits", "expected 0 (no quantisation) to 32");
    s.ft.force_full_scale = PerAxisNonNegative(ft, "force_full_scale", s.ft.force_full_scale);
    s.ft.torque_full_scale = PerAxisNonNegative(ft, "torque_full_scale", s.ft.torque_full_scale);
    if (s.ft.bits > 0 && !((s.ft.force_full_scale.array() > 0).all() && (s.ft.torque_full_scale.array() > 0).all()))
      ft.Fail("bits", "quantisation needs force_full_scale and torque_full_scale > 0");
    ft.RejectUnknown();
  }
  if (f.Has("imu")) {
    robot::Fields imu(f, f.Node("imu"), "noise.imu");
    ReadVectorNoise(imu, "gyro", s.imu.angular_velocity);
    ReadVectorNoise(imu, "accelerometer", s.imu.linear_acceleration);
    ReadVectorNoise(imu, "angular_acceleration", s.imu.angular_acceleration);
    s.imu.provides_angular_acceleration =
        imu.Boolean("provides_angular_acceleration", s.imu.provides_angular_acceleration);
    s.imu.gyro_bandwidth = imu.NonNegative("gyro_bandwidth", s.imu.gyro_bandwidth);
    s.imu.accelerometer_bandwidth = imu.NonNegative("accelerometer_bandwidth", s.imu.accelerometer_bandwidth);
    s.imu.output_rate = imu.NonNegative("output_rate", s.imu.output_rate);
    imu.RejectUnknown();
  }
  for (const auto& [key, encoder] : {std::pair<const char*, sim::EncoderNoise*>{"encoders", &s.encoders},
                                     std::pair<const char*, sim::EncoderNoise*>{"motor_encoders", &s.motor_encoders}}) {
    if (!f.Has(key)) continue;
    robot::Fields enc(f, f.Node(key), std::string("noise.") + key);
    encoder->sigma = enc.NonNegative("sigma", encoder->sigma);
    encoder->offset = enc.Number("offset", encoder->offset);
    encoder->ticks_per_revolution = enc.Integer("ticks_per_revolution", encoder->ticks_per_revolution);
    if (encoder->ticks_per_revolution < 0) enc.Fail("ticks_per_revolution", "expected 0 (none) or a positive count");
    enc.RejectUnknown();
  }
  s.motor_current_sigma = f.NonNegative("motor_current_sigma", s.motor_current_sigma);
  f.RejectUnknown();
  return s;
}

// A relative path resolves next to the scenario, then in the project's models folder.
std::string ResolveFile(const std::string& file, const std::string& base_dir, const robot::Fields& f,
                        const std::string& key, const std::string& what) {
  const fs::path p(file);
  if (file.empty()) f.Fail(key, "expected the path of " + what);
  if (p.is_absolute()) {
    if (!sim::IsRegularFile(p)) f.Fail(key, "file '" + file + "' not found (or not a file)");
    return p.string();
  }
  for (const fs::path& dir : {fs::path(base_dir), fs::path(robot::ModelsDirectory())}) {
    if (dir.empty()) continue;
    const fs::path candidate = (dir / p).lexically_normal();
    if (sim::IsRegularFile(candidate)) return candidate.string();
  }
  f.Fail(key, "file '" + file + "' not found next to the scenario nor in " + robot::ModelsDirectory());
}

std::string Join(const std::vector<std::string>& names) {
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
  return all;
}

// A rate: a period [s] that is a whole number of simulation steps.
double Period(robot::Fields& f, const std::string& key, double timestep, double fallback) {
  const double period = f.Positive(key, fallback);
  const double steps = period / timestep;
  if (std::abs(steps - std::round(steps)) > 1e-9 * steps || std::round(steps) < 1)
    f.Fail(key, "expected a multiple of the scene's timestep (" + robot::NumberText(timestep) + " s), got " +
                    robot::NumberText(period));
  return std::round(steps) * timestep;
}

// Applies `gains` (all the law's joints) and then `joint_gains` (per joint name prefix, the longest
// prefix winning) of node `c` to `values` (one vector per gain), and checks each against its
// minimum. runtime_only: only gains a law can change during a run are accepted.
void ResolveGains(robot::Fields& c, const std::string& path, const controllers::ControlLawInfo& info,
                  const ControllerSettings& settings, bool runtime_only,
                  std::map<std::string, Eigen::VectorXd>& values) {
  const int n = static_cast<int>(settings.setup.joints.size());
  std::string accepted;
  for (const controllers::GainSpec& spec : info.gains)
    if (spec.runtime || !runtime_only) accepted += (accepted.empty() ? "" : ", ") + spec.name + " [" + spec.unit + "]";
  const std::string expected =
      runtime_only ? "expected a gain of " + settings.law + " that can change during a run (" + accepted + ")"
                   : "expected a gain of " + settings.law + " (" + accepted + ")";
  auto read = [&](robot::Fields& g, const std::vector<bool>& applies) {
    for (const controllers::GainSpec& spec : info.gains) {
      if (!g.Has(spec.name)) continue;
      if (runtime_only && !spec.runtime) g.Fail(spec.name, "cannot change during a run; " + expected);
      const double v = g.Number(spec.name);
      for (int k = 0; k < n; ++k)
        if (applies[k]) values[spec.name](k) = v;
    }
    g.RejectUnknown(expected);
  };
  if (c.Has("gains")) {
    robot::Fields g(c, c.Node("gains"), path + ".gains");
    read(g, std::vector<bool>(n, true));
  }
  if (c.Has("joint_gains")) {
    const YAML::Node joints = c.Node("joint_gains");
    if (!joints.IsMap()) c.Fail("joint_gains", "expected a map: joint name prefix -> {gain: value}");
    // each joint takes the entry of its longest matching prefix (on top of `gains`)
    std::vector<size_t> longest(n, 0);
    std::vector<std::string> seen;
    for (const auto& kv : joints) {
      const std::string prefix = kv.first.as<std::string>();
      if (prefix.empty()) c.Fail("joint_gains", "expected joint name prefixes, got an empty one");
      if (std::find(seen.begin(), seen.end(), prefix) != seen.end()) c.Fail("joint_gains." + prefix, "given twice");
      seen.push_back(prefix);
      for (int k = 0; k < n; ++k)
        if (settings.setup.joint_names[k].rfind(prefix, 0) == 0) longest[k] = std::max(longest[k], prefix.size());
    }
    for (const auto& kv : joints) {
      const std::string prefix = kv.first.as<std::string>();
      robot::Fields g(c, kv.second, path + ".joint_gains." + prefix);
      std::vector<bool> applies(n, false);
      bool matches = false;
      for (int k = 0; k < n; ++k) {
        const bool match = settings.setup.joint_names[k].rfind(prefix, 0) == 0;
        matches |= match;
        applies[k] = match && prefix.size() == longest[k];
      }
      if (!matches)
        g.Fail("", "'" + prefix + "' matches none of this law's joints (groups " + Join(settings.groups) + ")");
      read(g, applies);
    }
  }
  for (const controllers::GainSpec& spec : info.gains)
    for (int k = 0; k < n; ++k)
      if (!(values[spec.name](k) >= spec.minimum))
        c.Fail("gains", spec.name + " of joint " + settings.setup.joint_names[k] +
                            ": expected >= " + robot::NumberText(spec.minimum) + " [" + spec.unit + "], got " +
                            robot::NumberText(values[spec.name](k)));
}

// The law's joints: its groups of the robot configuration, single joint names, or all; each
// joint in one law (law_of_joint: per scene joint, the law that drives it, or -1).
void ReadLawJoints(robot::Fields& c, int law, const sim::RobotLayout& layout, const robot::RobotConfig& robot,
                   std::vector<int>& law_of_joint, ControllerSettings& settings) {
  const YAML::Node groups = c.Node("groups");
  if (!groups)
    c.Fail("groups",
           "missing; expected a joint group, a list of them, or all (groups: " + robot.JointGroupNames() + ")");
  if (groups.IsScalar())
    settings.groups = {groups.as<std::string>()};
  else
    settings.groups = c.StringList("groups");
  if (settings.groups.empty()) c.Fail("groups", "expected at least one joint group (or all)");
  if (settings.groups.size() > 1 &&
      std::find(settings.groups.begin(), settings.groups.end(), "all") != settings.groups.end())
    c.Fail("groups", "'all' already means every joint; expected it alone");
  std::vector<std::string> joint_names;
  for (const std::string& g : settings.groups) {
    if (g == "all") {
      joint_names = layout.joint_names;
      continue;
    }
    const robot::RobotConfig::JointGroup* group = robot.FindJointGroup(g);
    if (group) {
      joint_names.insert(joint_names.end(), group->joints.begin(), group->joints.end());
    } else if (layout.FindJoint(g) >= 0) {
      joint_names.push_back(g);  // one joint by its name
    } else {
      c.Fail("groups", "'" + g + "' is neither a joint group of " + robot.source +
                           " nor a joint of the scene; groups are: all, " + robot.JointGroupNames());
    }
  }
  for (const std::string& name : joint_names) {
    const int k = layout.FindJoint(name);
    if (k < 0)
      c.Fail("groups", "joint '" + name + "' of the robot configuration is not in the scene " + layout.scene_file);
    if (law_of_joint[k] >= 0)
      c.Fail("groups", "joint '" + name + "' is already driven by controllers[" + std::to_string(law_of_joint[k]) +
                           "]; expected each joint in one law");
    law_of_joint[k] = law;
    settings.setup.joints.push_back(k);
    settings.setup.joint_names.push_back(name);
  }
}

// schedule: [{time, gains, joint_gains}], each on top of the gains before it.
void ReadGainSchedule(robot::Fields& c, const std::string& path, const controllers::ControlLawInfo& info,
                      double duration, ControllerSettings& settings) {
  if (!c.Has("schedule")) return;
  const YAML::Node list = c.Node("schedule");
  if (!list.IsSequence()) c.Fail("schedule", "expected a list of {time, gains, joint_gains}");
  std::map<std::string, Eigen::VectorXd> current = settings.setup.gains;
  double previous = -1;
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string entry_path = path + ".schedule[" + std::to_string(k) + "]";
    robot::Fields e(c, list[k], entry_path);
    ControllerSettings::GainChange change;
    change.time = e.Number("time");
    if (change.time < 0) e.Fail("time", "expected a time >= 0 [s]");
    if (change.time <= previous) e.Fail("time", "expected times in increasing order");
    if (change.time >= duration)
      e.Fail("time", "expected a time before the end of the run (duration " + robot::NumberText(duration) + " s)");
    previous = change.time;
    if (!e.Has("gains") && !e.Has("joint_gains")) e.Fail("", "expected gains or joint_gains to change");
    std::map<std::string, Eigen::VectorXd> next = current;
    ResolveGains(e, entry_path, info, settings, /*runtime_only=*/true, next);
    for (const auto& [name, values] : next)
      if (values != current.at(name)) change.gains[name] = values;
    e.RejectUnknown();
    current = next;
    settings.schedule.push_back(std::move(change));
  }
}

// controllers: a list of {law, groups, period, gains, joint_gains, schedule}; every joint in
// exactly one. Without the field: joint_pd with its default gains on every joint.
std::vector<ControllerSettings> ReadControllers(robot::Fields& f, const sim::RobotLayout& layout,
                                                const robot::RobotConfig& robot, double duration) {
  YAML::Node list = f.Node("controllers");
  if (!list) list = YAML::Load("[{law: joint_pd, groups: all}]");
  if (!list.IsSequence() || list.size() == 0) f.Fail("controllers", "expected a list of {law, groups, gains}");
  std::vector<int> law_of_joint(layout.num_joints(), -1);
  std::vector<ControllerSettings> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = "controllers[" + std::to_string(i) + "]";
    robot::Fields c(f, list[i], path);
    ControllerSettings settings;
    settings.law = c.String("law");
    const controllers::ControlLawInfo* info = controllers::FindControlLaw(settings.law);
    if (!info)
      c.Fail("law", "unknown control law '" + settings.law + "'; laws are: " + Join(controllers::ControlLawNames()));
    ReadLawJoints(c, static_cast<int>(i), layout, robot, law_of_joint, settings);
    settings.setup.period = Period(c, "period", layout.timestep, layout.timestep);
    // Gains: the law's defaults, then `gains` for all its joints, then `joint_gains` per joint
    // name prefix (the longest matching prefix wins).
    const int n = static_cast<int>(settings.setup.joints.size());
    for (const controllers::GainSpec& spec : info->gains)
      settings.setup.gains[spec.name] = Eigen::VectorXd::Constant(n, spec.default_value);
    ResolveGains(c, path, *info, settings, /*runtime_only=*/false, settings.setup.gains);
    ReadGainSchedule(c, path, *info, duration, settings);
    c.RejectUnknown();
    out.push_back(std::move(settings));
  }
  std::string missing;
  for (int k = 0; k < layout.num_joints(); ++k)
    if (law_of_joint[k] < 0) missing += (missing.empty() ? "" : ", ") + layout.joint_names[k];
  if (!missing.empty())
    f.Fail("controllers", "joints without a control law: " + missing + "; expected every joint in one (groups: all, " +
                              robot.JointGroupNames() + ")");
  return out;
}

// The files a scenario names, loaded once per process when CacheScenarioFiles(true) (a fuzzer or
// a sweep driver that loads thousands of scenarios of one robot): only successful loads are
// kept, keyed by the path, the file's size and its modification time (a scene's included files
// are not part of the key).
bool cache_scenario_files = false;
std::map<std::string, robot::RobotConfig> cached_robots;
std::map<std::string, sim::RobotLayout> cached_layouts;
std::set<std::string> cached_valid_urdfs;

std::string FileKey(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  const auto time = fs::last_write_time(path, ec);
  return path + "|" + std::to_string(size) + "|" + std::to_string(time.time_since_epoch().count());
}

robot::RobotConfig LoadRobotConfigOnce(const std::string& path) {
  if (!cache_scenario_files) return robot::LoadRobotConfig(path);
  const std::string key = FileKey(path);
  const auto it = cached_robots.find(key);
  if (it != cached_robots.end()) return it->second;
  return cached_robots.emplace(key, robot::LoadRobotConfig(path)).first->second;
}

sim::RobotLayout LoadSceneLayoutOnce(const std::string& path) {
  if (!cache_scenario_files) return sim::LoadSceneLayout(path);
  const std::string key = FileKey(path);
  const auto it = cached_layouts.find(key);
  if (it != cached_layouts.end()) return it->second;
  return cached_layouts.emplace(key, sim::LoadSceneLayout(path)).first->second;
}

void CheckUrdfOnce(const std::string& path) {
  const std::string key = cache_scenario_files ? FileKey(path) : std::string();
  if (cache_scenario_files && cached_valid_urdfs.count(key)) return;
  estimator::LoadRobotDescription(path);
  if (cache_scenario_files) cached_valid_urdfs.insert(key);
}

constexpr int kIcubOffsetSamples = 10;  // icub-main wholeBodyTorqueObserver: calibrateOffset(10)

// One scenario document read into a Scenario, section by section, every field checked against
// the schema table (scenario_schema.h) and every name against the scene and the robot.
class ScenarioParser {
 public:
  ScenarioParser(const YAML::Node& root, const std::string& file, const std::string& base_dir)
      : f_(root, file, "", &ScenarioSchema()), file_(file), base_dir_(base_dir) {}

  Scenario Parse();

 private:
  void ReadHeader();
  void ReadRobotAndScene();
  void ReadActuation();
  void ReadPlant();
  void ReadContactDetection();
  void ReadGravityCompensation();
  void ReadDecoupling();
  void CheckLawsSuitTheActuation();
  void ReadTrajectory();
  JointReference ReadJointReference(robot::Fields& r);
  void ReadExternalFt();
  void ReadJointTorqueSensors();
  void ReadPushes();
  void ReadSensorFaults();
  void ReadFtOffsetRecalibrations(robot::Fields& c);
  sim::SensorFault ReadSensorFault(robot::Fields& f);
  void ReadEstimator();
  void ReadEstimatorModel(robot::Fields& e);
  void ReadOutages(robot::Fields& e);
  void ReadFtOffsetCalibration(robot::Fields& e);
  void ReadModelErrors(robot::Fields& e);
  void ReadFrontEnd(robot::Fields& e);
  void DefaultFtOffsetCalibration();
  void ReadOutput();
  void ReadVideo(robot::Fields& o);
  std::string KnownJoints() const;

  robot::Fields f_;
  const std::string& file_;
  const std::string& base_dir_;
  sim::RobotLayout layout_;
  Scenario s_;
  bool offset_calibration_given_ = false;
};

Scenario ScenarioParser::Parse() {
  ReadHeader();
  ReadRobotAndScene();
  s_.controllers = ReadControllers(f_, layout_, s_.robot, s_.duration);
  ReadActuation();
  ReadTrajectory();
  ReadExternalFt();
  ReadJointTorqueSensors();
  ReadPushes();
  ReadSensorFaults();
  ReadEstimator();
  if (s_.contact_detection && !s_.estimator.enabled)
    f_.Fail("contact_detection", "needs the estimator (estimator.enabled: true)");
  if (s_.estimator.recalibrate_when_quiet.window > 0 && !s_.contact_detection)
    f_.Fail("estimator.ft_offset_calibration.recalibrate_when_quiet",
            "needs the contact detector (contact_detection: {...}), which says when there is no contact");
  if (s_.joint_torque_sensors && !s_.estimator.enabled)
    f_.Fail("joint_torque_sensors", "needs the estimator (estimator.enabled: true)");
  ReadOutput();
  f_.RejectUnknown();
  return s_;
}

void ScenarioParser::ReadHeader() {
  s_.source = file_;
  s_.name = f_.String("name");
  if (s_.name.empty() || s_.name.find_first_of("/\\ ") != std::string::npos || s_.name == "." || s_.name == "..")
    f_.Fail("name", "expected a non-empty name without spaces or slashes, not . or .. (it names the output folder)");
  s_.description = f_.String("description", "");
  s_.scene_file = ResolveFile(f_.String("scene"), base_dir_, f_, "scene", "an MJCF scene file");
  s_.duration = f_.Positive("duration");
  if (s_.duration > 1e6) f_.Fail("duration", "expected at most 1e6 s");
  s_.keyframe = f_.String("keyframe", "home");
  s_.noise = ReadNoise(f_, file_, s_.noise_preset);
}

// The robot configuration (names checked against its estimator URDF) and, from here on, every
// name against the scene itself.
void ScenarioParser::ReadRobotAndScene() {
  std::string robot_file = robot::DefaultRobotConfigFile();
  if (f_.Has("robot"))
    robot_file = ResolveFile(f_.String("robot"), base_dir_, f_, "robot", "a robot configuration (robot.yaml)");
  try {
    s_.robot = LoadRobotConfigOnce(robot_file);
  } catch (const robot::InputError& e) {
    f_.Fail("robot", e.what());
  }
  try {
    layout_ = LoadSceneLayoutOnce(s_.scene_file);
  } catch (const sim::SimError& e) {
    f_.Fail("scene", e.what());
  }
  if (s_.duration < layout_.timestep)
    f_.Fail("duration", "expected at least one timestep of the scene (" + std::to_string(layout_.timestep) + " s)");
  if (std::find(layout_.keyframe_names.begin(), layout_.keyframe_names.end(), s_.keyframe) ==
      layout_.keyframe_names.end())
    f_.Fail("keyframe", "unknown keyframe '" + s_.keyframe + "' in " + s_.scene_file);
}

std::string ScenarioParser::KnownJoints() const {
  std::string all;
  for (const auto& n : layout_.joint_names) all += (all.empty() ? "" : ", ") + n;
  return all;
}

// The actuation and what shapes it: the plant's scaling, contact detection, the gravity
// compensator and the decoupling, then whether each law suits the actuation.
void ScenarioParser::ReadActuation() {
  const std::string actuation = f_.String("actuation", "motors");
  if (actuation != "motors" && actuation != "ideal_joint_torque")
    f_.Fail("actuation", "expected motors (the robot configuration's motors and transmissions) or ideal_joint_torque");
  s_.actuation = actuation == "motors" ? Scenario::Actuation::kMotors : Scenario::Actuation::kIdealJointTorque;
  if (s_.actuation == Scenario::Actuation::kMotors && !s_.robot.has_motors())
    f_.Fail("actuation", "robot '" + s_.robot.name + "' has no motors (" + s_.robot.source + ": ideal_actuation: " +
                             s_.robot.ideal_actuation_reason + "); expected actuation: ideal_joint_torque");
  ReadPlant();
  ReadContactDetection();
  ReadGravityCompensation();
  ReadDecoupling();
  CheckLawsSuitTheActuation();
}

void ScenarioParser::ReadPlant() {
  if (!f_.Has("plant")) return;
  robot::Fields p(f_, f_.Node("plant"), "plant");
  std::string names;
  for (const auto& [name, parameter] : actuation::ScalableMotorParameters()) {
    names += (names.empty() ? "" : ", ") + name;
    if (!p.Has(name)) continue;
    const double factor = p.NonNegative(name, 1.0);
    // only the inductance and the frictions may vanish
    if (factor == 0 && name != "inductance" && name != "viscous_friction" && name != "static_friction")
      p.Fail(name, "expected a factor > 0 (only the inductance and the frictions may vanish)");
    s_.plant_scale.emplace_back(parameter, factor);
  }
  p.RejectUnknown("expected a motor parameter to scale (" + names + ")");
}

void ScenarioParser::ReadContactDetection() {
  if (!f_.Has("contact_detection")) return;
  robot::Fields c(f_, f_.Node("contact_detection"), "contact_detection");
  s_.contact_detection = c.Boolean("enabled", true);
  estimator::ContactDetectorSettings& d = s_.contact_detector;
  d.calibration_time = c.Positive("calibration_time", d.calibration_time);
  d.k = c.Positive("k", d.k);
  d.release_ratio = c.Positive("release_ratio", d.release_ratio);
  if (d.release_ratio > 1) c.Fail("release_ratio", "expected a ratio in (0, 1]");
  const std::string residual = c.String("residual", "force");
  if (residual != "force" && residual != "wrench")
    c.Fail("residual",
           "expected force (|f_measured - f_predicted|, eq. 6.1) or wrench (force and torque, each over its "
           "no-contact RMS)");
  d.residual = residual == "wrench" ? estimator::ContactDetectorSettings::Residual::kWrench
                                    : estimator::ContactDetectorSettings::Residual::kForce;
  c.RejectUnknown();
}

void ScenarioParser::ReadGravityCompensation() {
  if (!f_.Has("gravity_compensation")) return;
  robot::Fields g(f_, f_.Node("gravity_compensation"), "gravity_compensation");
  s_.gravity_compensation.enabled = g.Boolean("enabled", true);
  s_.gravity_compensation.period = Period(g, "period", layout_.timestep, s_.gravity_compensation.period);
  const std::string kinematics = g.String("kinematics", "imu");
  if (kinematics != "imu" && kinematics != "fixed_base") g.Fail("kinematics", "expected imu or fixed_base");
  s_.gravity_compensation.fixed_base = kinematics == "fixed_base";
  if (s_.gravity_compensation.fixed_base && layout_.floating_base)
    g.Fail("kinematics", "fixed_base needs a scene whose robot is welded to the world; this one floats");
  g.RejectUnknown();
}

void ScenarioParser::ReadDecoupling() {
  if (!f_.Has("decoupling")) return;
  robot::Fields d(f_, f_.Node("decoupling"), "decoupling");
  board::DecouplingOptions& o = s_.decoupling;
  o.back_emf_compensation = d.NonNegative("back_emf_compensation", o.back_emf_compensation);
  o.reflected_link_inertia = d.Boolean("reflected_link_inertia", o.reflected_link_inertia);
  o.load_torque = d.Boolean("load_torque", o.load_torque);
  o.shaft_speed_samples = d.Integer("shaft_speed_samples", o.shaft_speed_samples);
  o.command_filter_cutoff = d.NonNegative("command_filter_cutoff", o.command_filter_cutoff);
  o.coulomb_compensation = d.NonNegative("coulomb_compensation", o.coulomb_compensation);
  o.coulomb_speed = d.Positive("coulomb_speed", o.coulomb_speed);
  o.coulomb_at_rest = d.Boolean("coulomb_at_rest", o.coulomb_at_rest);
  if (o.shaft_speed_samples < 1 || o.shaft_speed_samples > 1000)
    d.Fail("shaft_speed_samples", "expected 1 to 1000 samples");
  d.RejectUnknown();
  // the decoupling exists only for laws that command joint accelerations
  bool decoupled = false;
  for (const ControllerSettings& c : s_.controllers)
    decoupled |= controllers::FindControlLaw(c.law)->output == controllers::ActuatorCommand::Kind::kJointAcceleration;
  if (!decoupled)
    f_.Fail("decoupling", "has no effect: no control law commands joint accelerations (position, torque, impedance)");
}

void ScenarioParser::CheckLawsSuitTheActuation() {
  for (size_t i = 0; i < s_.controllers.size(); ++i) {
    const controllers::ActuatorCommand::Kind output = controllers::FindControlLaw(s_.controllers[i].law)->output;
    const std::string field = "controllers[" + std::to_string(i) + "].law";
    if (output == controllers::ActuatorCommand::Kind::kMotorDuty)
      f_.Fail(field, "'" + s_.controllers[i].law +
                         "' commands motor duty directly; expected a law of joint torques or accelerations");
    if (output == controllers::ActuatorCommand::Kind::kJointAcceleration &&
        s_.actuation != Scenario::Actuation::kMotors)
      f_.Fail(field,
              "'" + s_.controllers[i].law +
                  "' commands joint accelerations through the decoupled motor input; expected actuation: motors");
  }
}

void ScenarioParser::ReadTrajectory() {
  s_.trajectory_start = f_.NonNegative("trajectory_start", 0);
  if (s_.trajectory_start >= s_.duration)
    f_.Fail("trajectory_start",
            "expected a time before the end of the run (duration " + robot::NumberText(s_.duration) + " s)");
  if (!f_.Has("trajectory")) return;
  const YAML::Node list = f_.Node("trajectory");
  if (!list.IsSequence()) f_.Fail("trajectory", "expected a list of joint references");
  for (size_t i = 0; i < list.size(); ++i) {
    robot::Fields r(f_, list[i], "trajectory[" + std::to_string(i) + "]");
    const JointReference ref = ReadJointReference(r);
    for (const auto& other : s_.references)
      if (other.joint == ref.joint) r.Fail("joint", "'" + ref.joint + "' already has a reference");
    s_.references.push_back(ref);
  }
}

JointReference ScenarioParser::ReadJointReference(robot::Fields& r) {
  JointReference ref;
  ref.joint = r.String("joint");
  if (layout_.FindJoint(ref.joint) < 0)
    r.Fail("joint", "unknown joint '" + ref.joint + "'; joints are: " + KnownJoints());
  const std::string kind = r.String("type");
  if (kind == "sine") {
    ref.kind = JointReference::Kind::kSine;
    if (r.Has("offset")) ref.offset = r.Number("offset");
    ref.amplitude = r.Number("amplitude");
    ref.frequency = r.NonNegative("frequency", 0);
    ref.phase = r.Number("phase", 0);
  } else if (kind == "waypoints") {
    ref.kind = JointReference::Kind::kWaypoints;
    const YAML::Node points = r.Node("points");
    if (!points || !points.IsSequence() || points.size() == 0)
      r.Fail("points", "expected a list of [time, position] pairs");
    double last_time = -1;
    for (size_t k = 0; k < points.size(); ++k) {
      const std::string field = "points[" + std::to_string(k) + "]";
      if (!points[k].IsSequence() || points[k].size() != 2) r.Fail(field, "expected [time [s], position [rad]]");
      double t = 0, q = 0;
      try {
        t = points[k][0].as<double>();
        q = points[k][1].as<double>();
      } catch (const YAML::BadConversion&) {
        r.Fail(field, "expected [time [s], position [rad]] as numbers");
      }
      if (!(t > last_time) || t < 0) r.Fail(field, "expected times that increase, starting at >= 0");
      last_time = t;
      ref.waypoints.emplace_back(t, q);
    }
  } else {
    r.Fail("type", "expected sine or waypoints, got '" + kind + "'");
  }
  r.RejectUnknown();
  return ref;
}

void ScenarioParser::ReadExternalFt() {
  if (!f_.Has("external_ft")) return;
  robot::Fields x(f_, f_.Node("external_ft"), "external_ft");
  sim::ExternalForceTorqueSensorSettings e;
  e.link = x.String("link");
  if (layout_.FindLink(e.link) < 0) x.Fail("link", "unknown link '" + e.link + "'");
  e.point_in_link = x.Vector3("point", e.point_in_link);
  e.force_sigma = x.NonNegative("force_sigma", 0);
  e.torque_sigma = x.NonNegative("torque_sigma", 0);
  e.seed = static_cast<uint64_t>(x.Integer("seed", 1));
  x.RejectUnknown();
  s_.external_ft = e;
}

void ScenarioParser::ReadJointTorqueSensors() {
  if (!f_.Has("joint_torque_sensors")) return;
  robot::Fields x(f_, f_.Node("joint_torque_sensors"), "joint_torque_sensors");
  if (!s_.external_ft) f_.Fail("joint_torque_sensors", "needs external_ft (the wrench they are compared with)");
  sim::JointTorqueSensorSettings j;
  auto check_joints = [&](const std::vector<std::string>& names, const std::string& key) {
    for (const std::string& n : names)
      if (std::find(layout_.joint_names.begin(), layout_.joint_names.end(), n) == layout_.joint_names.end())
        x.Fail(key, "unknown joint '" + n + "' (known: " + KnownJoints() + ")");
  };
  j.joints = x.StringList("joints");
  if (j.joints.empty()) x.Fail("joints", "expected at least one joint");
  check_joints(j.joints, "joints");
  s_.joint_torque_virtual_joints =
      x.Has("virtual_joints") ? x.StringList("virtual_joints") : std::vector<std::string>{};
  check_joints(s_.joint_torque_virtual_joints, "virtual_joints");
  j.sigma = x.NonNegative("sigma", 0);
  j.offset_sigma = x.NonNegative("offset_sigma", 0);
  j.seed = static_cast<uint64_t>(x.Integer("seed", 1));
  x.RejectUnknown();
  s_.joint_torque_sensors = j;
}

void ScenarioParser::ReadPushes() {
  if (!f_.Has("pushes")) return;
  const YAML::Node list = f_.Node("pushes");
  if (!list.IsSequence()) f_.Fail("pushes", "expected a list of pushes");
  for (size_t i = 0; i < list.size(); ++i) {
    robot::Fields p(f_, list[i], "pushes[" + std::to_string(i) + "]");
    sim::Push push;
    push.link = p.String("link");
    if (layout_.FindLink(push.link) < 0) {
      std::string all;
      for (const auto& n : layout_.link_names) all += (all.empty() ? "" : ", ") + n;
      p.Fail("link", "unknown link '" + push.link + "'; links are: " + all);
    }
    push.point_in_link = p.Vector3("point", Eigen::Vector3d::Zero());
    push.force_world = p.Vector3("force", Eigen::Vector3d::Zero());
    push.torque_world = p.Vector3("torque", Eigen::Vector3d::Zero());
    push.start_time = p.NonNegative("start", 0);
    push.duration = p.Positive("duration");
    push.sensed_by_skin = p.Boolean("sensed_by_skin", true);
    push.ramp_time = p.NonNegative("ramp", 0);
    if (push.ramp_time > push.duration / 2)
      p.Fail("ramp", "expected at most half the duration (" + robot::NumberText(push.duration / 2) + " s)");
    p.RejectUnknown();
    s_.pushes.push_back(push);
  }
}

void ScenarioParser::ReadSensorFaults() {
  if (!f_.Has("faults")) return;
  const YAML::Node list = f_.Node("faults");
  if (!list.IsSequence()) f_.Fail("faults", "expected a list of faults");
  sim::SensorChannelNames names;
  for (const sim::ForceTorqueSensorLayout& ft : layout_.ft) names.ft_sensors.push_back(ft.name);
  names.joints = layout_.joint_names;
  if (s_.actuation == Scenario::Actuation::kMotors && s_.robot.has_motors())
    names.motors = sim::MotorNames(s_.robot.actuation, layout_.joint_names);
  for (size_t i = 0; i < list.size(); ++i) {
    robot::Fields f(f_, list[i], "faults[" + std::to_string(i) + "]");
    s_.faults.push_back(ReadSensorFault(f));
    try {
      sim::SensorFaults check({s_.faults.back()}, names, 1);
    } catch (const std::invalid_argument& e) {
      f.Fail("channel", e.what());
    }
    f.RejectUnknown();
  }
}

sim::SensorFault ScenarioParser::ReadSensorFault(robot::Fields& f) {
  using Kind = sim::SensorFault::Kind;
  sim::SensorFault fault;
  fault.channel = f.String("channel");
  const std::string kind = f.String("kind");
  const auto& kinds = sim::SensorFaultKindNames();
  const auto it = std::find(kinds.begin(), kinds.end(), kind);
  if (it == kinds.end()) {
    std::string all;
    for (const std::string& k : kinds) all += (all.empty() ? "" : ", ") + k;
    f.Fail("kind", "unknown fault '" + kind + "'; expected one of: " + all);
  }
  fault.kind = static_cast<Kind>(it - kinds.begin());
  fault.start = f.NonNegative("start", 0);
  if (f.Has("duration")) fault.duration = f.Positive("duration");
  const bool sized = fault.kind != Kind::kDropout && fault.kind != Kind::kBurstLoss && fault.kind != Kind::kNan;
  if (sized) fault.magnitude = f.Number("magnitude");
  if (!sized && f.Has("magnitude")) f.Fail("magnitude", "not expected for a " + kind + " fault");
  if (fault.kind == Kind::kSaturation && !(fault.magnitude > 0))
    f.Fail("magnitude", "expected the full scale, a positive number");
  if (fault.kind == Kind::kBurstLoss) {
    fault.lost = f.Integer("lost", 0);
    fault.of = f.Integer("of", 0);
  }
  return fault;
}

void ScenarioParser::ReadEstimator() {
  s_.estimator.urdf = s_.robot.estimator_urdf;
  if (f_.Has("estimator")) {
    robot::Fields e(f_, f_.Node("estimator"), "estimator");
    EstimatorScenarioSettings& es = s_.estimator;
    es.enabled = e.Boolean("enabled", true);
    es.period = Period(e, "period", layout_.timestep, es.period);
    ReadEstimatorModel(e);
    auto window = [&](const std::string& key, int fallback) {
      const int w = e.Integer(key, fallback);
      if (w < 3 || w > 200) e.Fail(key, "expected a window of 3 to 200 samples");
      return w;
    };
    ReadOutages(e);
    ReadFtOffsetCalibration(e);
    es.velocity_window = window("velocity_window", es.velocity_window);
    es.acceleration_window = window("acceleration_window", es.acceleration_window);
    es.imu_window = window("imu_window", es.imu_window);
    const std::string search = e.String("window_search", "icub");
    if (search != "full" && search != "icub")
      e.Fail("window_search",
             "expected full (every window each sample) or icub (iCub's ctrlLib: +-1 sample per sample)");
    es.window_search = search == "icub" ? estimator::AdaptiveWindowSettings::Search::kIcub
                                        : estimator::AdaptiveWindowSettings::Search::kFull;
    if (e.Has("encoder_threshold")) es.encoder_threshold = e.Positive("encoder_threshold");
    if (e.Has("gyro_threshold")) es.gyro_threshold = e.Positive("gyro_threshold");
    es.max_sample_age = e.Positive("max_sample_age", es.max_sample_age);
    ReadFrontEnd(e);
    ReadModelErrors(e);
    e.RejectUnknown();
  }
  if (!offset_calibration_given_) DefaultFtOffsetCalibration();
}

// front_end: adaptive_windows (the thesis') or whole_body_dynamics, with low_pass's cut-offs.
void ScenarioParser::ReadFrontEnd(robot::Fields& e) {
  EstimatorScenarioSettings& es = s_.estimator;
  const std::string front_end = e.String("front_end", "adaptive_windows");
  if (front_end != "adaptive_windows" && front_end != "whole_body_dynamics")
    e.Fail("front_end", "expected adaptive_windows (the thesis') or whole_body_dynamics (today's low-pass filters)");
  using FrontEnd = estimator::EstimatorSettings::FrontEnd;
  es.front_end = front_end == "adaptive_windows" ? FrontEnd::kAdaptiveWindows : FrontEnd::kWholeBodyDynamics;
  if (!e.Has("low_pass")) return;
  if (es.front_end != FrontEnd::kWholeBodyDynamics) e.Fail("low_pass", "only with front_end: whole_body_dynamics");
  robot::Fields l(e, e.Node("low_pass"), "estimator.low_pass");
  estimator::LowPassFrontEndSettings& lp = es.low_pass;
  lp.ft_cutoff = l.Positive("ft_cutoff", lp.ft_cutoff);
  lp.imu_cutoff = l.Positive("imu_cutoff", lp.imu_cutoff);
  lp.joint_velocity_cutoff = l.Positive("joint_velocity_cutoff", lp.joint_velocity_cutoff);
  lp.joint_acceleration_cutoff = l.Positive("joint_acceleration_cutoff", lp.joint_acceleration_cutoff);
  lp.use_joint_acceleration = l.Boolean("use_joint_acceleration", lp.use_joint_acceleration);
  l.RejectUnknown();
}

// What the estimator reads and models: derivatives, joint angles, kinematic source, URDF.
void ScenarioParser::ReadEstimatorModel(robot::Fields& e) {
  EstimatorScenarioSettings& es = s_.estimator;
  const std::string derivatives = e.String("derivatives", "differentiate");
  if (derivatives != "differentiate" && derivatives != "exact")
    e.Fail("derivatives",
           "expected differentiate (adaptive-window from the encoders) or exact (oracle from the truth)");
  es.exact_derivatives = derivatives == "exact";
  const std::string positions = e.String("joint_positions", "joint_encoders");
  if (positions == "joint_encoders") {
    es.joint_positions = EstimatorScenarioSettings::JointPositions::kJointEncoders;
  } else if (positions == "motor_encoders") {
    es.joint_positions = EstimatorScenarioSettings::JointPositions::kMotorEncoders;
  } else if (positions == "mean") {
    es.joint_positions = EstimatorScenarioSettings::JointPositions::kMean;
  } else {
    e.Fail("joint_positions",
           "expected joint_encoders, motor_encoders (the hall encoders through the transmissions) or mean (of the "
           "two)");
  }
  if (es.joint_positions != EstimatorScenarioSettings::JointPositions::kJointEncoders &&
      s_.actuation != Scenario::Actuation::kMotors)
    e.Fail("joint_positions", "the motor encoders need the motors in the loop (actuation: motors)");
  const std::string kinematics = e.String("kinematics", "imu");
  if (kinematics != "imu" && kinematics != "fixed_base") e.Fail("kinematics", "expected imu or fixed_base");
  es.fixed_base_kinematics = kinematics == "fixed_base";
  if (es.fixed_base_kinematics && layout_.floating_base)
    e.Fail("kinematics", "fixed_base needs a scene whose robot is welded to the world; this one floats");
  if (e.Has("urdf")) {
    const fs::path p(e.String("urdf"));
    es.urdf = (p.is_absolute() || base_dir_.empty() ? p : fs::path(base_dir_) / p).lexically_normal().string();
    if (!sim::IsRegularFile(es.urdf)) e.Fail("urdf", "file '" + es.urdf + "' not found");
  }
  try {
    CheckUrdfOnce(es.urdf);
  } catch (const estimator::DescriptionError& error) {
    e.Fail("urdf", error.what());
  }
}

void ScenarioParser::ReadOutages(robot::Fields& e) {
  if (!e.Has("outages")) return;
  if (!s_.estimator.enabled) e.Fail("outages", "the estimator is off (enabled: false): no virtual torques to cut");
  const YAML::Node list = e.Node("outages");
  if (!list.IsSequence()) e.Fail("outages", "expected a list of {start, duration}");
  double previous_end = -1;
  for (size_t k = 0; k < list.size(); ++k) {
    robot::Fields o(e, list[k], "estimator.outages[" + std::to_string(k) + "]");
    const double start = o.Number("start"), duration = o.Positive("duration");
    if (start < 0) o.Fail("start", "expected a time >= 0 [s]");
    if (start >= s_.duration)
      o.Fail("start", "expected a time before the end of the run (duration " + robot::NumberText(s_.duration) + " s)");
    if (start < previous_end) o.Fail("start", "expected outages in time order, not overlapping");
    previous_end = start + duration;
    s_.estimator.outages.emplace_back(start, duration);
    o.RejectUnknown();
  }
}

// recalibrations: [{time}], increasing, after the start-up calibration's start, within the run.
void ScenarioParser::ReadFtOffsetRecalibrations(robot::Fields& c) {
  if (!c.Has("recalibrations")) return;
  const YAML::Node list = c.Node("recalibrations");
  if (!list.IsSequence()) c.Fail("recalibrations", "expected a list of {time}");
  std::vector<double>& times = s_.estimator.ft_offset_recalibration_times;
  for (size_t k = 0; k < list.size(); ++k) {
    robot::Fields r(c, list[k], "estimator.ft_offset_calibration.recalibrations[" + std::to_string(k) + "]");
    const double t = r.Positive("time");
    const double after = times.empty() ? s_.estimator.ft_offset_calibration_start.value_or(0) : times.back();
    if (!(t > after) || t >= s_.duration)
      r.Fail("time", "expected a time after " + robot::NumberText(after) +
                         " s (the calibration before it) and before "
                         "the end of the run (" +
                         robot::NumberText(s_.duration) + " s)");
    times.push_back(t);
    r.RejectUnknown();
  }
}

void ScenarioParser::ReadFtOffsetCalibration(robot::Fields& e) {
  if (!e.Has("ft_offset_calibration")) return;
  EstimatorScenarioSettings& es = s_.estimator;
  const YAML::Node n = e.Node("ft_offset_calibration");
  if (n.IsScalar()) {
    es.ft_offset_calibration_samples = e.Boolean("ft_offset_calibration", true) ? kIcubOffsetSamples : 0;
  } else {
    robot::Fields c(e, n, "estimator.ft_offset_calibration");
    es.ft_offset_calibration_samples = c.Integer("samples", kIcubOffsetSamples);
    if (es.ft_offset_calibration_samples < 1) c.Fail("samples", "expected at least 1 sample");
    if (c.Has("start")) {
      es.ft_offset_calibration_start = c.NonNegative("start", 0);
      if (*es.ft_offset_calibration_start >= s_.duration)
        c.Fail("start",
               "expected a time before the end of the run (duration " + robot::NumberText(s_.duration) + " s)");
    }
    ReadFtOffsetRecalibrations(c);
    if (c.Has("recalibrate_when_quiet")) {
      robot::Fields q(c, c.Node("recalibrate_when_quiet"), "estimator.ft_offset_calibration.recalibrate_when_quiet");
      es.recalibrate_when_quiet.window = q.Positive("window");
      es.recalibrate_when_quiet.interval = q.Positive("interval", es.recalibrate_when_quiet.window);
      q.RejectUnknown();
    }
    c.RejectUnknown();
  }
  offset_calibration_given_ = true;
}

// Model errors: one map per kind, link name -> factor or shift.
void ScenarioParser::ReadModelErrors(robot::Fields& e) {
  EstimatorScenarioSettings& es = s_.estimator;
  auto per_link = [&](const std::string& key, auto read) {
    if (!e.Has(key)) return;
    const YAML::Node node = e.Node(key);
    if (!node.IsMap()) e.Fail(key, "expected a map: link name -> value");
    robot::Fields links(e, node, "estimator." + key);
    for (const auto& kv : node) {
      const std::string link = kv.first.as<std::string>();
      if (layout_.FindLink(link) < 0) links.Fail(link, "unknown link '" + link + "'");
      read(links, link);
    }
  };
  per_link("mass_scale",
           [&](robot::Fields& l, const std::string& link) { es.mass_scale.emplace_back(link, l.Positive(link)); });
  per_link("inertia_scale",
           [&](robot::Fields& l, const std::string& link) { es.inertia_scale.emplace_back(link, l.Positive(link)); });
  per_link("com_shift",
           [&](robot::Fields& l, const std::string& link) { es.com_shift.emplace_back(link, l.Vector3(link)); });
}

// Without the field: calibrated (iCub's 10 samples) when the sensors have F/T offsets.
void ScenarioParser::DefaultFtOffsetCalibration() {
  const sim::VectorChannelNoise &force = s_.noise.ft.force, &torque = s_.noise.ft.torque;
  const bool offsets =
      force.random_offsets() || torque.random_offsets() || !force.offset.isZero() || !torque.offset.isZero();
  s_.estimator.ft_offset_calibration_samples = offsets ? kIcubOffsetSamples : 0;
}

void ScenarioParser::ReadOutput() {
  if (!f_.Has("output")) return;
  robot::Fields o(f_, f_.Node("output"), "output");
  s_.output.csv = o.Boolean("csv", true);
  s_.output.csv_every_ticks = o.Integer("csv_every_ticks", 1);
  const std::string format = o.String("format", "csv");
  if (format == "csv" || format == "mat" || format == "both")
    s_.output.format = format == "csv"   ? OutputSettings::Format::kCsv
                       : format == "mat" ? OutputSettings::Format::kMat
                                         : OutputSettings::Format::kBoth;
  else
    o.Fail("format", "expected csv (one CSV file per stream), mat (one MATLAB v7.3 file, run.mat) or both");
  s_.output.mat_deflate = o.Integer("mat_deflate", 0);
  if (s_.output.mat_deflate < 0 || s_.output.mat_deflate > 9)
    o.Fail("mat_deflate", "expected an integer from 0 (chunks as they are) to 9 (deflate's smallest)");
  s_.output.limb_contacts = o.Boolean("limb_contacts", false);
  if (s_.output.limb_contacts && !s_.estimator.enabled)
    o.Fail("limb_contacts", "needs the estimator (estimator.enabled: true)");
  if (s_.output.csv_every_ticks < 1) o.Fail("csv_every_ticks", "expected an integer >= 1");
  if (o.Has("video")) ReadVideo(o);
  o.RejectUnknown();
}

void ScenarioParser::ReadVideo(robot::Fields& o) {
  const YAML::Node vnode = o.Node("video");
  VideoSettings& v = s_.output.video;
  if (vnode.IsScalar()) {
    try {
      v.enabled = vnode.as<bool>();
    } catch (const YAML::BadConversion&) {
      o.Fail("video", "expected true, false or a map of video settings");
    }
    return;
  }
  robot::Fields vf(o, vnode, "output.video");
  v.enabled = vf.Boolean("enabled", true);
  v.width = vf.Integer("width", v.width);
  v.height = vf.Integer("height", v.height);
  if (v.width < 16 || v.height < 16 || v.width % 2 || v.height % 2)
    vf.Fail("width", "expected even sizes of at least 16 pixels");
  v.fps = vf.Positive("fps", v.fps);
  if (v.fps > 1000) vf.Fail("fps", "expected at most 1000 frames/s (one per simulation tick)");
  v.newtons_per_meter = vf.Positive("newtons_per_meter", v.newtons_per_meter);
  v.transparent_robot = vf.Boolean("transparent_robot", v.transparent_robot);
  v.shadows = vf.Boolean("shadows", v.shadows);
  v.scale_bar = vf.Boolean("scale_bar", v.scale_bar);
  v.camera_follow_base = vf.Boolean("camera_follow_base", v.camera_follow_base);
  v.camera_azimuth = vf.Number("camera_azimuth", v.camera_azimuth);
  v.camera_elevation = vf.Number("camera_elevation", v.camera_elevation);
  v.camera_distance = vf.Positive("camera_distance", v.camera_distance);
  v.camera_lookat = vf.Vector3("camera_lookat", v.camera_lookat);
  if (vf.Has("inset")) {
    v.inset_link = vf.String("inset");
    if (layout_.FindLink(v.inset_link) < 0) vf.Fail("inset", "unknown link '" + v.inset_link + "'");
    if (!s_.estimator.enabled) vf.Fail("inset", "needs the estimator (estimator.enabled: true)");
  }
  vf.RejectUnknown();
}

Scenario Parse(const YAML::Node& root, const std::string& file, const std::string& base_dir) {
  return ScenarioParser(root, file, base_dir).Parse();
}

}  // namespace

namespace {

// Applies one override to the document (see scenario.h).
void ApplyOverride(YAML::Node& root, const ScenarioOverride& o, const std::string& source) {
  const std::string where = source + ": --set " + o.path + ": ";
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw robot::InputError(where + "the value '" + o.value + "' is not YAML: " + e.msg);
  }
  // tokens: keys and [index] parts, in order
  struct Step {
    std::string key;
    long index = -1;  // >= 0: a sequence index
  };
  std::vector<Step> steps;
  size_t i = 0;
  while (i < o.path.size()) {
    if (o.path[i] == '.') {
      ++i;
      continue;
    }
    if (o.path[i] == '[') {
      const size_t close = o.path.find(']', i);
      if (close == std::string::npos) throw robot::InputError(where + "expected ']' after '['");
      const std::string digits = o.path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        throw robot::InputError(where + "expected a whole number in [" + digits + "]");
      steps.push_back({"", std::stol(digits)});
      i = close + 1;
      continue;
    }
    const size_t end = o.path.find_first_of(".[", i);
    steps.push_back({o.path.substr(i, end == std::string::npos ? std::string::npos : end - i), -1});
    i = end == std::string::npos ? o.path.size() : end;
  }
  if (steps.empty()) throw robot::InputError(where + "expected a field path");
  YAML::Node node;
  node.reset(root);
  std::string walked;
  for (size_t k = 0; k < steps.size(); ++k) {
    const Step& step = steps[k];
    const bool last = k + 1 == steps.size();
    if (step.index >= 0) {
      if (!node.IsSequence())
        throw robot::InputError(where + (walked.empty() ? "the document" : walked) +
                                " is not a list; expected a field name, not [" + std::to_string(step.index) + "]");
      if (static_cast<size_t>(step.index) >= node.size())
        throw robot::InputError(where + walked + " has " + std::to_string(node.size()) +
                                " entries; expected an index below that");
      walked += "[" + std::to_string(step.index) + "]";
      if (last) {
        node[static_cast<size_t>(step.index)] = value;
        return;
      }
      YAML::Node next = node[static_cast<size_t>(step.index)];
      node.reset(next);
    } else {
      if (!node.IsMap() && !node.IsNull())
        throw robot::InputError(where + walked + " is " +
                                (node.IsScalar() ? "'" + node.Scalar() + "', not a map" : std::string("not a map")) +
                                "; expected no field '" + step.key + "' below it (set the whole field instead, e.g. " +
                                walked + "={..., " + step.key + ": ...})");
      walked += (walked.empty() ? "" : ".") + step.key;
      if (last) {
        node[step.key] = value;
        return;
      }
      if (!node[step.key].IsDefined() || node[step.key].IsNull())
        node[step.key] = YAML::Node(YAML::NodeType::Map);  // a new map
      YAML::Node next = node[step.key];
      node.reset(next);
    }
  }
}

}  // namespace

ScenarioOverride ParseScenarioOverride(const std::string& assignment) {
  const size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw robot::InputError("--set " + assignment + ": expected field=value, e.g. controllers[0].gains.stiffness=30");
  return {assignment.substr(0, equals), assignment.substr(equals + 1)};
}

void CacheScenarioFiles(bool cache) {
  cache_scenario_files = cache;
  if (cache) return;
  cached_robots.clear();
  cached_layouts.clear();
  cached_valid_urdfs.clear();
}

Scenario LoadScenarioText(const std::string& text, const std::string& source, const std::string& base_dir,
                          const std::vector<ScenarioOverride>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw robot::InputError(source + ": line " + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw robot::InputError(source + ": document: empty; expected a scenario map");
  for (const ScenarioOverride& o : overrides) ApplyOverride(root, o, source);
  try {
    return Parse(root, source, base_dir);
  } catch (const YAML::Exception& e) {
    throw robot::InputError(source + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Scenario LoadScenarioFile(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  std::ifstream in(path);
  if (!in) throw robot::InputError(path + ": file: cannot be opened; expected a scenario YAML file");
  std::stringstream text;
  text << in.rdbuf();
  const fs::path folder = fs::path(path).parent_path();
  return LoadScenarioText(text.str(), path, folder.empty() ? "." : folder.string(), overrides);
}

const std::string& DefaultScenarioText() {
  static const std::string text = kDefaultScenarioYaml;
  return text;
}

Scenario DefaultScenario(const std::vector<ScenarioOverride>& overrides) {
  return LoadScenarioText(DefaultScenarioText(), "<built-in default scenario>", "", overrides);
}

}  // namespace forcesim::scenarios::config