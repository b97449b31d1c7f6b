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
#include "sim/files.h"
#include "sim/robot_layout.h"

namespace forcesim::scenarios {
namespace {

namespace fs = std::filesystem;

// A per-axis figure >= 0 given as one number (all axes) or as [x, y, z].
Eigen::Vector3d PerAxisNonNegative(Fields& f, const std::string& key, const Eigen::Vector3d& fallback) {
  if (!f.Has(key)) return f.Vector3(key, fallback);
  const Eigen::Vector3d v = f.Node(key).IsSequence() ? f.Vector3(key) : Eigen::Vector3d::Constant(f.Number(key));
  if (!(v.array() >= 0).all()) f.Fail(key, "expected a number >= 0 or a list of three [x, y, z]");
  return v;
}

void ReadVectorNoise(Fields& f, const std::string& prefix, sim::VectorChannelNoise& noise) {
  noise.sigma = PerAxisNonNegative(f, prefix + "_sigma", noise.sigma);
  noise.offset = f.Vector3(prefix + "_offset", noise.offset);
  noise.offset_sigma = PerAxisNonNegative(f, prefix + "_offset_sigma", noise.offset_sigma);
  noise.drift_rate_sigma = PerAxisNonNegative(f, prefix + "_drift_rate_sigma", noise.drift_rate_sigma);
}

sim::SensorNoiseSettings ReadNoise(const YAML::Node& node, const std::string& file, std::string& preset_name) {
  auto preset = [&](const std::string& name, const std::string& field) {
    if (name == "ideal") return sim::SensorNoiseSettings::Ideal();
    if (name == "realistic" || name == "icub_2010") return sim::SensorNoiseSettings::Realistic();
    if (name == "fine") return sim::SensorNoiseSettings::Fine();
    throw InputError(file + ": " + field + ": expected ideal, realistic (= icub_2010) or fine, got '" + name + "'");
  };
  if (!node) {
    preset_name = "ideal";
    return sim::SensorNoiseSettings::Ideal();
  }
  if (node.IsScalar()) {
    preset_name = node.as<std::string>();
    return preset(preset_name, "noise");
  }
  Fields f(node, file, "noise");
  preset_name = f.String("preset", "ideal");
  sim::SensorNoiseSettings s = preset(preset_name, "noise.preset");
  if (f.Has("seed")) {
    const YAML::Node seed = f.Node("seed");
    try {
      const std::string text = seed.as<std::string>();
      if (text.empty() || text[0] == '-') throw YAML::BadConversion(seed.Mark());
      s.seed = seed.as<uint64_t>();
    } catch (const YAML::BadConversion&) {
      f.Fail("seed", "expected an integer from 0 to 18446744073709551615 (2^64 - 1), got " + DescribeYamlValue(seed));
    }
  }
  if (f.Has("ft")) {
    Fields ft(f.Node("ft"), file, "noise.ft");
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
    Fields imu(f.Node("imu"), file, "noise.imu");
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
    Fields enc(f.Node(key), file, std::string("noise.") + key);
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
std::string ResolveFile(const std::string& file, const std::string& base_dir, const Fields& f, const std::string& key,
                        const std::string& what) {
  const fs::path p(file);
  if (file.empty()) f.Fail(key, "expected the path of " + what);
  if (p.is_absolute()) {
    if (!IsRegularFile(p)) f.Fail(key, "file '" + file + "' not found (or not a file)");
    return p.string();
  }
  for (const fs::path& dir : {fs::path(base_dir), fs::path(ModelsDirectory())}) {
    if (dir.empty()) continue;
    const fs::path candidate = (dir / p).lexically_normal();
    if (IsRegularFile(candidate)) return candidate.string();
  }
  f.Fail(key, "file '" + file + "' not found next to the scenario nor in " + ModelsDirectory());
}

std::string Join(const std::vector<std::string>& names) {
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
  return all;
}

// A rate: a period [s] that is a whole number of simulation steps.
double Period(Fields& f, const std::string& key, double timestep, double fallback) {
  const double period = f.Positive(key, fallback);
  const double steps = period / timestep;
  if (std::abs(steps - std::round(steps)) > 1e-9 * steps || std::round(steps) < 1)
    f.Fail(key,
           "expected a multiple of the scene's timestep (" + NumberText(timestep) + " s), got " + NumberText(period));
  return std::round(steps) * timestep;
}

// Applies `gains` (all the law's joints) and then `joint_gains` (per joint name prefix, the longest
// prefix winning) of node `c` to `values` (one vector per gain), and checks each against its
// minimum. runtime_only: only gains a law can change during a run are accepted.
void ResolveGains(Fields& c, const std::string& path, const controllers::ControlLawInfo& info,
                  const ControllerSettings& settings, bool runtime_only,
                  std::map<std::string, Eigen::VectorXd>& values) {
  const int n = static_cast<int>(settings.setup.joints.size());
  std::string accepted;
  for (const controllers::GainSpec& spec : info.gains)
    if (spec.runtime || !runtime_only) accepted += (accepted.empty() ? "" : ", ") + spec.name + " [" + spec.unit + "]";
  const std::string expected =
      runtime_only ? "expected a gain of " + settings.law + " that can change during a run (" + accepted + ")"
                   : "expected a gain of " + settings.law + " (" + accepted + ")";
  auto read = [&](Fields& g, const std::vector<bool>& applies) {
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
    Fields g(c.Node("gains"), c.file(), path + ".gains");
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
      Fields g(kv.second, c.file(), path + ".joint_gains." + prefix);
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
        c.Fail("gains", spec.name + " of joint " + settings.setup.joint_names[k] + ": expected >= " +
                            NumberText(spec.minimum) + " [" + spec.unit + "], got " + NumberText(values[spec.name](k)));
}

// controllers: a list of {law, groups, period, gains, joints}; every joint in exactly one. Without
// the field: joint_pd with its default gains on every joint.
std::vector<ControllerSettings> ReadControllers(Fields& f, const sim::RobotLayout& layout,
                                                const robot::RobotConfig& robot, double duration) {
  YAML::Node list = f.Node("controllers");
  if (!list) list = YAML::Load("[{law: joint_pd, groups: all}]");
  if (!list.IsSequence() || list.size() == 0) f.Fail("controllers", "expected a list of {law, groups, gains}");
  std::vector<int> law_of_joint(layout.num_joints(), -1);
  std::vector<ControllerSettings> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = "controllers[" + std::to_string(i) + "]";
    Fields c(list[i], f.file(), path);
    ControllerSettings settings;
    settings.law = c.String("law");
    const controllers::ControlLawInfo* info = controllers::FindControlLaw(settings.law);
    if (!info) {
      c.Fail("law", "unknown control law '" + settings.law + "'; laws are: " + Join(controllers::ControlLawNames()));
    }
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
      law_of_joint[k] = static_cast<int>(i);
      settings.setup.joints.push_back(k);
      settings.setup.joint_names.push_back(name);
    }
    settings.setup.period = Period(c, "period", layout.timestep, layout.timestep);

    // Gains: the law's defaults, then `gains` for all its joints, then `joint_gains` per joint
    // name prefix (the longest matching prefix wins).
    const int n = static_cast<int>(settings.setup.joints.size());
    for (const controllers::GainSpec& spec : info->gains)
      settings.setup.gains[spec.name] = Eigen::VectorXd::Constant(n, spec.default_value);
    ResolveGains(c, path, *info, settings, /*runtime_only=*/false, settings.setup.gains);

    // schedule: [{time, gains, joint_gains}], each on top of the gains before it.
    if (c.Has("schedule")) {
      const YAML::Node list = c.Node("schedule");
      if (!list.IsSequence()) c.Fail("schedule", "expected a list of {time, gains, joint_gains}");
      std::map<std::string, Eigen::VectorXd> current = settings.setup.gains;
      double previous = -1;
      for (size_t k = 0; k < list.size(); ++k) {
        const std::string entry_path = path + ".schedule[" + std::to_string(k) + "]";
        Fields e(list[k], f.file(), entry_path);
        ControllerSettings::GainChange change;
        change.time = e.Number("time");
        if (change.time < 0) e.Fail("time", "expected a time >= 0 [s]");
        if (change.time <= previous) e.Fail("time", "expected times in increasing order");
        if (change.time >= duration)
          e.Fail("time", "expected a time before the end of the run (duration " + NumberText(duration) + " s)");
        previous = change.time;
        if (!e.Has("gains") && !e.Has("joint_gains")) e.Fail("", "expected gains or joint_gains to change");
        std::map<std::string, Eigen::VectorXd> next = current;
        ResolveGains(e, entry_path, *info, settings, /*runtime_only=*/true, next);
        for (const auto& [name, values] : next)
          if (values != current.at(name)) change.gains[name] = values;
        e.RejectUnknown();
        current = next;
        settings.schedule.push_back(std::move(change));
      }
    }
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
  LoadRobotDescription(path);
  if (cache_scenario_files) cached_valid_urdfs.insert(key);
}

Scenario Parse(const YAML::Node& root, const std::string& file, const std::string& base_dir) {
  Fields f(root, file, "");
  Scenario s;
  s.source = file;
  s.name = f.String("name");
  if (s.name.empty() || s.name.find_first_of("/\\ ") != std::string::npos || s.name == "." || s.name == "..")
    f.Fail("name", "expected a non-empty name without spaces or slashes, not . or .. (it names the output folder)");
  s.description = f.String("description", "");
  s.scene_file = ResolveFile(f.String("scene"), base_dir, f, "scene", "an MJCF scene file");
  s.duration = f.Positive("duration");
  if (s.duration > 1e6) f.Fail("duration", "expected at most 1e6 s");
  s.keyframe = f.String("keyframe", "home");
  s.noise = ReadNoise(f.Node("noise"), file, s.noise_preset);

  // The robot configuration (names checked against its estimator URDF) and, below, every name
  // against the scene itself.
  std::string robot_file = robot::DefaultRobotConfigFile();
  if (f.Has("robot")) {
    robot_file = ResolveFile(f.String("robot"), base_dir, f, "robot", "a robot configuration (robot.yaml)");
  }
  try {
    s.robot = LoadRobotConfigOnce(robot_file);
  } catch (const InputError& e) {
    f.Fail("robot", e.what());
  }
  sim::RobotLayout layout;
  try {
    layout = LoadSceneLayoutOnce(s.scene_file);
  } catch (const sim::SimError& e) {
    f.Fail("scene", e.what());
  }
  if (s.duration < layout.timestep)
    f.Fail("duration", "expected at least one timestep of the scene (" + std::to_string(layout.timestep) + " s)");
  if (std::find(layout.keyframe_names.begin(), layout.keyframe_names.end(), s.keyframe) == layout.keyframe_names.end())
    f.Fail("keyframe", "unknown keyframe '" + s.keyframe + "' in " + s.scene_file);
  auto known_joints = [&] {
    std::string all;
    for (const auto& n : layout.joint_names) all += (all.empty() ? "" : ", ") + n;
    return all;
  };

  s.controllers = ReadControllers(f, layout, s.robot, s.duration);
  const std::string actuation = f.String("actuation", "motors");
  if (actuation != "motors" && actuation != "ideal_joint_torque")
    f.Fail("actuation", "expected motors (the robot configuration's motors and transmissions) or ideal_joint_torque");
  s.actuation = actuation == "motors" ? Scenario::Actuation::kMotors : Scenario::Actuation::kIdealJointTorque;
  if (f.Has("plant")) {
    Fields p(f.Node("plant"), file, "plant");
    std::string names;
    for (const auto& [name, parameter] : sim::ScalableMotorParameters()) {
      names += (names.empty() ? "" : ", ") + name;
      if (!p.Has(name)) continue;
      const double factor = p.NonNegative(name, 1.0);
      // only the inductance and the frictions may vanish
      if (factor == 0 && name != "inductance" && name != "viscous_friction" && name != "static_friction")
        p.Fail(name, "expected a factor > 0 (only the inductance and the frictions may vanish)");
      s.plant_scale.emplace_back(parameter, factor);
    }
    p.RejectUnknown("expected a motor parameter to scale (" + names + ")");
  }
  if (f.Has("contact_detection")) {
    Fields c(f.Node("contact_detection"), file, "contact_detection");
    s.contact_detection = c.Boolean("enabled", true);
    s.contact_detector.calibration_time = c.Positive("calibration_time", s.contact_detector.calibration_time);
    s.contact_detector.k = c.Positive("k", s.contact_detector.k);
    s.contact_detector.release_ratio = c.Positive("release_ratio", s.contact_detector.release_ratio);
    if (s.contact_detector.release_ratio > 1) c.Fail("release_ratio", "expected a ratio in (0, 1]");
    const std::string residual = c.String("residual", "force");
    if (residual != "force" && residual != "wrench")
      c.Fail("residual",
             "expected force (|f_measured - f_predicted|, eq. 6.1) or wrench (force and torque, each over its "
             "no-contact RMS)");
    s.contact_detector.residual = residual == "wrench" ? estimator::ContactDetectorSettings::Residual::kWrench
                                                       : estimator::ContactDetectorSettings::Residual::kForce;
    c.RejectUnknown();
  }
  if (f.Has("gravity_compensation")) {
    Fields g(f.Node("gravity_compensation"), file, "gravity_compensation");
    s.gravity_compensation.enabled = g.Boolean("enabled", true);
    s.gravity_compensation.period = Period(g, "period", layout.timestep, s.gravity_compensation.period);
    const std::string kinematics = g.String("kinematics", "imu");
    if (kinematics != "imu" && kinematics != "fixed_base") g.Fail("kinematics", "expected imu or fixed_base");
    s.gravity_compensation.fixed_base = kinematics == "fixed_base";
    if (s.gravity_compensation.fixed_base && layout.floating_base)
      g.Fail("kinematics", "fixed_base needs a scene whose robot is welded to the world; this one floats");
    g.RejectUnknown();
  }
  if (f.Has("decoupling")) {
    Fields d(f.Node("decoupling"), file, "decoupling");
    s.decoupling.back_emf_compensation = d.NonNegative("back_emf_compensation", s.decoupling.back_emf_compensation);
    s.decoupling.reflected_link_inertia = d.Boolean("reflected_link_inertia", s.decoupling.reflected_link_inertia);
    s.decoupling.load_torque = d.Boolean("load_torque", s.decoupling.load_torque);
    s.decoupling.shaft_speed_samples = d.Integer("shaft_speed_samples", s.decoupling.shaft_speed_samples);
    s.decoupling.command_filter_cutoff = d.NonNegative("command_filter_cutoff", s.decoupling.command_filter_cutoff);
    s.decoupling.coulomb_compensation = d.NonNegative("coulomb_compensation", s.decoupling.coulomb_compensation);
    s.decoupling.coulomb_speed = d.Positive("coulomb_speed", s.decoupling.coulomb_speed);
    s.decoupling.coulomb_at_rest = d.Boolean("coulomb_at_rest", s.decoupling.coulomb_at_rest);
    if (s.decoupling.shaft_speed_samples < 1 || s.decoupling.shaft_speed_samples > 1000)
      d.Fail("shaft_speed_samples", "expected 1 to 1000 samples");
    d.RejectUnknown();
    // the decoupling exists only for laws that command joint accelerations
    bool decoupled = false;
    for (const ControllerSettings& c : s.controllers)
      decoupled |= controllers::FindControlLaw(c.law)->output == controllers::ActuatorCommand::Kind::kJointAcceleration;
    if (!decoupled)
      f.Fail("decoupling", "has no effect: no control law commands joint accelerations (position, torque, impedance)");
  }
  for (size_t i = 0; i < s.controllers.size(); ++i) {
    const controllers::ActuatorCommand::Kind output = controllers::FindControlLaw(s.controllers[i].law)->output;
    const std::string field = "controllers[" + std::to_string(i) + "].law";
    if (output == controllers::ActuatorCommand::Kind::kMotorDuty)
      f.Fail(field, "'" + s.controllers[i].law +
                        "' commands motor duty directly; expected a law of joint torques or accelerations");
    if (output == controllers::ActuatorCommand::Kind::kJointAcceleration && s.actuation != Scenario::Actuation::kMotors)
      f.Fail(field, "'" + s.controllers[i].law +
                        "' commands joint accelerations through the decoupled motor input; expected actuation: motors");
  }

  s.trajectory_start = f.NonNegative("trajectory_start", 0);
  if (s.trajectory_start >= s.duration)
    f.Fail("trajectory_start", "expected a time before the end of the run (duration " + NumberText(s.duration) + " s)");
  if (f.Has("trajectory")) {
    const YAML::Node list = f.Node("trajectory");
    if (!list.IsSequence()) f.Fail("trajectory", "expected a list of joint references");
    for (size_t i = 0; i < list.size(); ++i) {
      Fields r(list[i], file, "trajectory[" + std::to_string(i) + "]");
      JointReference ref;
      ref.joint = r.String("joint");
      if (layout.FindJoint(ref.joint) < 0)
        r.Fail("joint", "unknown joint '" + ref.joint + "'; joints are: " + known_joints());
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
      for (const auto& other : s.references)
        if (other.joint == ref.joint) r.Fail("joint", "'" + ref.joint + "' already has a reference");
      s.references.push_back(ref);
    }
  }

  if (f.Has("external_ft")) {
    Fields x(f.Node("external_ft"), file, "external_ft");
    sim::ExternalForceTorqueSensorSettings e;
    e.link = x.String("link");
    if (layout.FindLink(e.link) < 0) x.Fail("link", "unknown link '" + e.link + "'");
    e.point_in_link = x.Vector3("point", e.point_in_link);
    e.force_sigma = x.NonNegative("force_sigma", 0);
    e.torque_sigma = x.NonNegative("torque_sigma", 0);
    e.seed = static_cast<uint64_t>(x.Integer("seed", 1));
    x.RejectUnknown();
    s.external_ft = e;
  }
  if (f.Has("joint_torque_sensors")) {
    Fields x(f.Node("joint_torque_sensors"), file, "joint_torque_sensors");
    if (!s.external_ft) f.Fail("joint_torque_sensors", "needs external_ft (the wrench they are compared with)");
    sim::JointTorqueSensorSettings j;
    auto check_joints = [&](const std::vector<std::string>& names, const std::string& key) {
      for (const std::string& n : names)
        if (std::find(layout.joint_names.begin(), layout.joint_names.end(), n) == layout.joint_names.end())
          x.Fail(key, "unknown joint '" + n + "' (known: " + known_joints() + ")");
    };
    j.joints = x.StringList("joints");
    if (j.joints.empty()) x.Fail("joints", "expected at least one joint");
    check_joints(j.joints, "joints");
    s.joint_torque_virtual_joints =
        x.Has("virtual_joints") ? x.StringList("virtual_joints") : std::vector<std::string>{};
    check_joints(s.joint_torque_virtual_joints, "virtual_joints");
    j.sigma = x.NonNegative("sigma", 0);
    j.offset_sigma = x.NonNegative("offset_sigma", 0);
    j.seed = static_cast<uint64_t>(x.Integer("seed", 1));
    x.RejectUnknown();
    s.joint_torque_sensors = j;
  }
  if (f.Has("pushes")) {
    const YAML::Node list = f.Node("pushes");
    if (!list.IsSequence()) f.Fail("pushes", "expected a list of pushes");
    for (size_t i = 0; i < list.size(); ++i) {
      Fields p(list[i], file, "pushes[" + std::to_string(i) + "]");
      sim::Push push;
      push.link = p.String("link");
      if (layout.FindLink(push.link) < 0) {
        std::string all;
        for (const auto& n : layout.link_names) all += (all.empty() ? "" : ", ") + n;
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
        p.Fail("ramp", "expected at most half the duration (" + NumberText(push.duration / 2) + " s)");
      p.RejectUnknown();
      s.pushes.push_back(push);
    }
  }

  s.estimator.urdf = s.robot.estimator_urdf;
  constexpr int kIcubOffsetSamples = 10;  // icub-main wholeBodyTorqueObserver: calibrateOffset(10)
  bool offset_calibration_given = false;
  if (f.Has("estimator")) {
    Fields e(f.Node("estimator"), file, "estimator");
    s.estimator.enabled = e.Boolean("enabled", true);
    s.estimator.period = Period(e, "period", layout.timestep, s.estimator.period);
    const std::string derivatives = e.String("derivatives", "differentiate");
    if (derivatives != "differentiate" && derivatives != "exact")
      e.Fail("derivatives",
             "expected differentiate (adaptive-window from the encoders) or exact (oracle from the truth)");
    s.estimator.exact_derivatives = derivatives == "exact";
    const std::string positions = e.String("joint_positions", "joint_encoders");
    if (positions == "joint_encoders") {
      s.estimator.joint_positions = EstimatorScenarioSettings::JointPositions::kJointEncoders;
    } else if (positions == "motor_encoders") {
      s.estimator.joint_positions = EstimatorScenarioSettings::JointPositions::kMotorEncoders;
    } else if (positions == "mean") {
      s.estimator.joint_positions = EstimatorScenarioSettings::JointPositions::kMean;
    } else {
      e.Fail("joint_positions",
             "expected joint_encoders, motor_encoders (the hall encoders through the transmissions) or "
             "mean (of the two)");
    }
    if (s.estimator.joint_positions != EstimatorScenarioSettings::JointPositions::kJointEncoders &&
        s.actuation != Scenario::Actuation::kMotors)
      e.Fail("joint_positions", "the motor encoders need the motors in the loop (actuation: motors)");
    const std::string kinematics = e.String("kinematics", "imu");
    if (kinematics != "imu" && kinematics != "fixed_base") e.Fail("kinematics", "expected imu or fixed_base");
    s.estimator.fixed_base_kinematics = kinematics == "fixed_base";
    if (s.estimator.fixed_base_kinematics && layout.floating_base)
      e.Fail("kinematics", "fixed_base needs a scene whose robot is welded to the world; this one floats");
    if (e.Has("urdf")) {
      const std::string urdf = e.String("urdf");
      const fs::path p(urdf);
      s.estimator.urdf = (p.is_absolute() || base_dir.empty() ? p : fs::path(base_dir) / p).lexically_normal().string();
      if (!IsRegularFile(s.estimator.urdf)) e.Fail("urdf", "file '" + s.estimator.urdf + "' not found");
    }
    try {
      CheckUrdfOnce(s.estimator.urdf);
    } catch (const DescriptionError& error) {
      e.Fail("urdf", error.what());
    }
    auto window = [&](const std::string& key, int fallback) {
      const int w = e.Integer(key, fallback);
      if (w < 3 || w > 200) e.Fail(key, "expected a window of 3 to 200 samples");
      return w;
    };
    if (e.Has("outages")) {
      if (!s.estimator.enabled) e.Fail("outages", "the estimator is off (enabled: false): no virtual torques to cut");
      const YAML::Node list = e.Node("outages");
      if (!list.IsSequence()) e.Fail("outages", "expected a list of {start, duration}");
      double previous_end = -1;
      for (size_t k = 0; k < list.size(); ++k) {
        Fields o(list[k], file, "estimator.outages[" + std::to_string(k) + "]");
        const double start = o.Number("start"), duration = o.Positive("duration");
        if (start < 0) o.Fail("start", "expected a time >= 0 [s]");
        if (start >= s.duration)
          o.Fail("start", "expected a time before the end of the run (duration " + NumberText(s.duration) + " s)");
        if (start < previous_end) o.Fail("start", "expected outages in time order, not overlapping");
        previous_end = start + duration;
        s.estimator.outages.emplace_back(start, duration);
        o.RejectUnknown();
      }
    }
    if (e.Has("ft_offset_calibration")) {
      const YAML::Node n = e.Node("ft_offset_calibration");
      if (n.IsScalar()) {
        s.estimator.ft_offset_calibration_samples = e.Boolean("ft_offset_calibration", true) ? kIcubOffsetSamples : 0;
      } else {
        Fields c(n, file, "estimator.ft_offset_calibration");
        s.estimator.ft_offset_calibration_samples = c.Integer("samples", kIcubOffsetSamples);
        if (s.estimator.ft_offset_calibration_samples < 1) c.Fail("samples", "expected at least 1 sample");
        if (c.Has("start")) {
          s.estimator.ft_offset_calibration_start = c.NonNegative("start", 0);
          if (*s.estimator.ft_offset_calibration_start >= s.duration)
            c.Fail("start", "expected a time before the end of the run (duration " + NumberText(s.duration) + " s)");
        }
        c.RejectUnknown();
      }
      offset_calibration_given = true;
    }
    s.estimator.velocity_window = window("velocity_window", s.estimator.velocity_window);
    s.estimator.acceleration_window = window("acceleration_window", s.estimator.acceleration_window);
    s.estimator.imu_window = window("imu_window", s.estimator.imu_window);
    const std::string search = e.String("window_search", "icub");
    if (search != "full" && search != "icub")
      e.Fail("window_search",
             "expected full (every window each sample) or icub (iCub's ctrlLib: +-1 sample per sample)");
    s.estimator.window_search = search == "icub" ? estimator::AdaptiveWindowSettings::Search::kIcub
                                                 : estimator::AdaptiveWindowSettings::Search::kFull;
    if (e.Has("encoder_threshold")) s.estimator.encoder_threshold = e.Positive("encoder_threshold");
    if (e.Has("gyro_threshold")) s.estimator.gyro_threshold = e.Positive("gyro_threshold");
    // model errors: one map per kind, link name -> factor or shift
    auto per_link = [&](const std::string& key, auto read) {
      if (!e.Has(key)) return;
      const YAML::Node node = e.Node(key);
      if (!node.IsMap()) e.Fail(key, "expected a map: link name -> value");
      Fields links(node, file, "estimator." + key);
      for (const auto& kv : node) {
        const std::string link = kv.first.as<std::string>();
        if (layout.FindLink(link) < 0) links.Fail(link, "unknown link '" + link + "'");
        read(links, link);
      }
    };
    per_link("mass_scale",
             [&](Fields& l, const std::string& link) { s.estimator.mass_scale.emplace_back(link, l.Positive(link)); });
    per_link("inertia_scale", [&](Fields& l, const std::string& link) {
      s.estimator.inertia_scale.emplace_back(link, l.Positive(link));
    });
    per_link("com_shift",
             [&](Fields& l, const std::string& link) { s.estimator.com_shift.emplace_back(link, l.Vector3(link)); });
    e.RejectUnknown();
  }
  if (!offset_calibration_given) {
    const sim::VectorChannelNoise &force = s.noise.ft.force, &torque = s.noise.ft.torque;
    const bool offsets =
        force.random_offsets() || torque.random_offsets() || !force.offset.isZero() || !torque.offset.isZero();
    s.estimator.ft_offset_calibration_samples = offsets ? kIcubOffsetSamples : 0;
  }

  if (s.contact_detection && !s.estimator.enabled)
    f.Fail("contact_detection", "needs the estimator (estimator.enabled: true)");
  if (s.joint_torque_sensors && !s.estimator.enabled)
    f.Fail("joint_torque_sensors", "needs the estimator (estimator.enabled: true)");
  if (f.Has("output")) {
    Fields o(f.Node("output"), file, "output");
    s.output.csv = o.Boolean("csv", true);
    s.output.csv_every_ticks = o.Integer("csv_every_ticks", 1);
    s.output.limb_contacts = o.Boolean("limb_contacts", false);
    if (s.output.limb_contacts && !s.estimator.enabled)
      o.Fail("limb_contacts", "needs the estimator (estimator.enabled: true)");
    if (s.output.csv_every_ticks < 1) o.Fail("csv_every_ticks", "expected an integer >= 1");
    if (o.Has("video")) {
      const YAML::Node vnode = o.Node("video");
      VideoSettings& v = s.output.video;
      if (vnode.IsScalar()) {
        try {
          v.enabled = vnode.as<bool>();
        } catch (const YAML::BadConversion&) {
          o.Fail("video", "expected true, false or a map of video settings");
        }
      } else {
        Fields vf(vnode, file, "output.video");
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
          if (layout.FindLink(v.inset_link) < 0) vf.Fail("inset", "unknown link '" + v.inset_link + "'");
          if (!s.estimator.enabled) vf.Fail("inset", "needs the estimator (estimator.enabled: true)");
        }
        vf.RejectUnknown();
      }
    }
    o.RejectUnknown();
  }
  f.RejectUnknown();
  return s;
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
    throw InputError(where + "the value '" + o.value + "' is not YAML: " + e.msg);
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
      if (close == std::string::npos) throw InputError(where + "expected ']' after '['");
      const std::string digits = o.path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(where + "expected a whole number in [" + digits + "]");
      steps.push_back({"", std::stol(digits)});
      i = close + 1;
      continue;
    }
    const size_t end = o.path.find_first_of(".[", i);
    steps.push_back({o.path.substr(i, end == std::string::npos ? std::string::npos : end - i), -1});
    i = end == std::string::npos ? o.path.size() : end;
  }
  if (steps.empty()) throw InputError(where + "expected a field path");
  YAML::Node node;
  node.reset(root);
  std::string walked;
  for (size_t k = 0; k < steps.size(); ++k) {
    const Step& step = steps[k];
    const bool last = k + 1 == steps.size();
    if (step.index >= 0) {
      if (!node.IsSequence())
        throw InputError(where + (walked.empty() ? "the document" : walked) +
                         " is not a list; expected a field name, not [" + std::to_string(step.index) + "]");
      if (static_cast<size_t>(step.index) >= node.size())
        throw InputError(where + walked + " has " + std::to_string(node.size()) +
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
        throw InputError(where + walked + " is " +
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
    throw InputError("--set " + assignment + ": expected field=value, e.g. controllers[0].gains.stiffness=30");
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
    throw InputError(source + ": line " + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(source + ": document: empty; expected a scenario map");
  for (const ScenarioOverride& o : overrides) ApplyOverride(root, o, source);
  try {
    return Parse(root, source, base_dir);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Scenario LoadScenarioFile(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": file: cannot be opened; expected a scenario YAML file");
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

}  // namespace forcesim::scenarios
