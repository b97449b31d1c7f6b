#include "models/robot_config/robot_config.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "estimator/robot_description.h"
#include "models/robot_config/data_files.h"
#include "models/robot_config/yaml_fields.h"
#include "sim/transmission.h"

namespace forcesim::robot {
namespace fs = std::filesystem;

const RobotConfig::JointGroup* RobotConfig::FindJointGroup(const std::string& group) const {
  for (const JointGroup& g : joint_groups)
    if (g.name == group) return &g;
  return nullptr;
}

std::string RobotConfig::JointGroupNames() const {
  std::string all;
  for (const JointGroup& g : joint_groups) all += (all.empty() ? "" : ", ") + g.name;
  return all;
}

std::string DefaultRobotConfigFile() { return (fs::path(ModelsDirectory()) / "icub" / "robot.yaml").string(); }

namespace {

Eigen::MatrixXd Matrix(Fields& f, const std::string& key, int n) {
  const YAML::Node node = f.Node(key);
  const std::string expected =
      "expected a " + std::to_string(n) + "x" + std::to_string(n) + " matrix [[...], ...] of numbers";
  if (!node || !node.IsSequence() || static_cast<int>(node.size()) != n) f.Fail(key, expected);
  Eigen::MatrixXd m(n, n);
  for (int r = 0; r < n; ++r) {
    if (!node[r].IsSequence() || static_cast<int>(node[r].size()) != n) f.Fail(key, expected);
    for (int c = 0; c < n; ++c) {
      try {
        m(r, c) = node[r][c].as<double>();
      } catch (const YAML::BadConversion&) {
        f.Fail(key, expected);
      }
      if (!std::isfinite(m(r, c))) f.Fail(key, expected);
    }
  }
  return m;
}

using MotorTypes = std::map<std::string, actuation::BrushlessMotorParameters>;

// Motor types: named parameter sets, each with its source.
MotorTypes ReadMotorTypes(Fields& f, const std::string& path) {
  const YAML::Node types = f.Node("motor_types");
  if (!types || !types.IsMap()) f.Fail("motor_types", "expected a map: motor type -> parameters");
  MotorTypes type_of;
  for (const auto& kv : types) {
    actuation::BrushlessMotorParameters m;
    m.name = kv.first.as<std::string>();
    Fields p(kv.second, path, "motor_types." + m.name);
    m.resistance = p.Positive("resistance");
    m.inductance = p.NonNegative("inductance", 0);
    m.torque_constant = p.Positive("torque_constant");
    m.back_emf_constant = p.Positive("back_emf_constant");
    m.rotor_inertia = p.Positive("rotor_inertia");
    m.viscous_friction = p.NonNegative("viscous_friction", 0);
    m.static_friction = p.NonNegative("static_friction", 0);
    m.supply_voltage = p.Positive("supply_voltage");
    m.duty_per_volt = p.Positive("duty_per_volt");
    m.duty_full_scale = p.Positive("duty_full_scale");
    m.source = p.String("source");
    p.RejectUnknown();
    type_of[m.name] = m;
  }
  return type_of;
}

// A motor named `name` with the parameters of `type`.
void AddMotorOfType(const MotorTypes& type_of, Fields& t, const std::string& key, const std::string& type,
                    const std::string& name, actuation::ActuationParameters& actuation) {
  const auto it = type_of.find(type);
  if (it == type_of.end()) t.Fail(key, "motor type '" + type + "' has no parameters in motor_types");
  actuation::BrushlessMotorParameters m = it->second;
  m.name = name;
  actuation.motors.push_back(m);
}

// Optional: the static friction of this transmission's n motors (the last n added) measured on
// the robot, in place of their types' [N m, shaft side], with its own source.
void ReadFrictionOverride(Fields& t, int n, actuation::ActuationParameters& actuation) {
  if (!t.Has("static_friction")) {
    if (t.Has("friction_source")) t.Fail("friction_source", "only beside static_friction");
    return;
  }
  const YAML::Node list = t.Node("static_friction");
  const bool scalar = list.IsScalar();
  if (!scalar && !(list.IsSequence() && static_cast<int>(list.size()) == n))
    t.Fail("static_friction", "expected one value per motor (" + std::to_string(n) + ") [N m, shaft side]");
  const std::string source = t.String("friction_source");
  if (source.empty()) t.Fail("friction_source", "expected where the friction values come from");
  for (int k = 0; k < n; ++k) {
    const double value = scalar ? t.NonNegative("static_friction", 0) : list[k].as<double>();
    if (!std::isfinite(value) || value < 0) t.Fail("static_friction", "expected finite values >= 0 [N m]");
    actuation::BrushlessMotorParameters& m = actuation.motors[actuation.motors.size() - n + k];
    m.static_friction = value;
    m.source += "; static friction: " + source;
  }
}

// Coupled transmissions: joints, one motor type per motor, M2J, gear ratios.
void ReadCoupledTransmissions(Fields& f, const std::string& path, const MotorTypes& type_of,
                              actuation::ActuationParameters& actuation) {
  const YAML::Node coupled = f.Node("transmissions");
  if (coupled && !coupled.IsSequence()) f.Fail("transmissions", "expected a list of transmissions");
  for (size_t i = 0; coupled && i < coupled.size(); ++i) {
    Fields t(coupled[i], path, "transmissions[" + std::to_string(i) + "]");
    actuation::TransmissionParameters tr;
    tr.name = t.String("name");
    tr.joints = t.StringList("joints");
    const int n = static_cast<int>(tr.joints.size());
    const std::vector<std::string> motor_types = t.StringList("motor_types");
    if (static_cast<int>(motor_types.size()) != n)
      t.Fail("motor_types", "expected one motor type per joint (" + std::to_string(n) + ")");
    for (int k = 0; k < n; ++k) {
      tr.motors.push_back(tr.name + "_m" + std::to_string(k));
      AddMotorOfType(type_of, t, "motor_types", motor_types[k], tr.motors.back(), actuation);
    }
    tr.motor_to_joint = Matrix(t, "motor_to_joint", n);
    const YAML::Node gears = t.Node("gear_ratio");
    if (!gears || !gears.IsSequence() || static_cast<int>(gears.size()) != n)
      t.Fail("gear_ratio", "expected one gear ratio per motor (" + std::to_string(n) + ")");
    tr.gear_ratio.resize(n);
    for (int k = 0; k < n; ++k) {
      tr.gear_ratio(k) = gears[k].as<double>();
      if (!std::isfinite(tr.gear_ratio(k)) || !(tr.gear_ratio(k) > 0))
        t.Fail("gear_ratio", "expected finite ratios > 0");
    }
    tr.source = t.String("source");
    ReadFrictionOverride(t, n, actuation);
    t.RejectUnknown();
    actuation.transmissions.push_back(tr);
  }
}

// One motor per joint: a list of {joints, motor_type, gear_ratio, source}, optionally
// static_friction (one value for each joint's motor) with its friction_source.
void ReadSingleJointTransmissions(Fields& f, const std::string& path, const MotorTypes& type_of,
                                  actuation::ActuationParameters& actuation) {
  const YAML::Node single = f.Node("single_joint_transmissions");
  if (single && !single.IsSequence())
    f.Fail("single_joint_transmissions", "expected a list of {joints, motor_type, gear_ratio, source}");
  for (size_t i = 0; single && i < single.size(); ++i) {
    Fields t(single[i], path, "single_joint_transmissions[" + std::to_string(i) + "]");
    const std::vector<std::string> joints = t.StringList("joints");
    const std::string type = t.String("motor_type");
    const double gear = t.Positive("gear_ratio");
    const std::string source = t.String("source");
    for (const std::string& joint : joints) {
      actuation::TransmissionParameters tr;
      tr.name = joint;
      tr.joints = {joint};
      tr.motors = {joint + "_motor"};
      AddMotorOfType(type_of, t, "motor_type", type, tr.motors[0], actuation);
      ReadFrictionOverride(t, 1, actuation);
      tr.motor_to_joint = Eigen::MatrixXd::Identity(1, 1);
      tr.gear_ratio = Eigen::VectorXd::Constant(1, gear);
      tr.source = source;
      actuation.transmissions.push_back(tr);
    }
    t.RejectUnknown();
  }
}

void ReadActuation(Fields& f, const std::string& path, const estimator::RobotDescription& description, RobotConfig& r) {
  actuation::ActuationParameters& actuation = r.actuation;
  if (f.Has("ideal_actuation")) {
    // no motors: why, in the file's own words; no motor field may be given beside it
    r.ideal_actuation_reason = f.String("ideal_actuation");
    if (r.ideal_actuation_reason.empty()) f.Fail("ideal_actuation", "expected the reason the robot has no motors");
    for (const char* key : {"motor_types", "transmissions", "single_joint_transmissions"})
      if (f.Has(key)) f.Fail(key, "not expected beside ideal_actuation (a robot without motors)");
    return;
  }
  if (!f.Has("motor_types") && !f.Has("transmissions") && !f.Has("single_joint_transmissions")) {
    // a configuration for the estimator alone (offline mode never drives motors)
    r.ideal_actuation_reason = "no motors given in " + path + ": a configuration for the estimator alone";
    return;
  }
  const MotorTypes type_of = ReadMotorTypes(f, path);
  ReadCoupledTransmissions(f, path, type_of, actuation);
  ReadSingleJointTransmissions(f, path, type_of, actuation);
  // The whole map must be valid on the URDF's joints: invertible couplings, each joint and
  // motor in one transmission.
  std::vector<std::string> joints;
  for (const estimator::JointDescription& j : description.joints)
    if (j.movable()) joints.push_back(j.name);
  try {
    actuation::Transmission check(actuation, joints);
  } catch (const std::invalid_argument& e) {
    f.Fail("transmissions", e.what());
  }
}

YAML::Node ReadRobotYaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": file: cannot be opened; expected a robot configuration YAML file");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": line " + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(path + ": document: empty; expected a robot configuration map");
  return root;
}

void NeedLink(const estimator::RobotDescription& description, const RobotConfig& r, Fields& fields,
              const std::string& key, const std::string& link) {
  if (description.FindLink(link) < 0) fields.Fail(key, "unknown link '" + link + "' in " + r.estimator_urdf);
}

void ReadFtSensorLabels(Fields& f, const std::string& path, const estimator::RobotDescription& description,
                        RobotConfig& r) {
  const YAML::Node sensors = f.Node("ft_sensors");
  if (!sensors || !sensors.IsSequence()) f.Fail("ft_sensors", "expected a list of {sensor, limb}");
  for (size_t i = 0; i < sensors.size(); ++i) {
    Fields s(sensors[i], path, "ft_sensors[" + std::to_string(i) + "]");
    RobotConfig::ForceTorqueSensorLabel label{s.String("sensor"), s.String("limb")};
    if (description.FindForceTorqueSensor(label.sensor) < 0)
      s.Fail("sensor", "unknown F/T sensor '" + label.sensor + "' in " + r.estimator_urdf);
    s.RejectUnknown();
    r.ft_sensors.push_back(label);
  }
}

void ReadDefaultContacts(Fields& f, const std::string& path, const estimator::RobotDescription& description,
                         RobotConfig& r) {
  const YAML::Node contacts = f.Node("default_contacts");
  if (!contacts || !contacts.IsSequence()) f.Fail("default_contacts", "expected a list of {link, point}");
  for (size_t i = 0; i < contacts.size(); ++i) {
    Fields c(contacts[i], path, "default_contacts[" + std::to_string(i) + "]");
    estimator::DefaultContact d;
    d.link = c.String("link");
    NeedLink(description, r, c, "link", d.link);
    d.point_in_link = c.Vector3("point", Eigen::Vector3d::Zero());
    c.RejectUnknown();
    r.default_contacts.push_back(d);
  }
}

// Every movable joint in exactly one group.
void ReadJointGroups(Fields& f, const std::string& path, const estimator::RobotDescription& description,
                     RobotConfig& r) {
  const YAML::Node groups = f.Node("joint_groups");
  if (!groups || !groups.IsMap()) f.Fail("joint_groups", "expected a map: group name -> [joints]");
  Fields g(groups, path, "joint_groups");
  std::map<std::string, std::string> group_of_joint;
  for (const auto& kv : groups) {
    RobotConfig::JointGroup group;
    group.name = kv.first.as<std::string>();
    if (group.name == "all") g.Fail(group.name, "'all' is reserved (it means every joint)");
    group.joints = g.StringList(group.name);
    for (size_t k = 0; k < group.joints.size(); ++k) {
      const std::string& joint = group.joints[k];
      const std::string field = group.name + "[" + std::to_string(k) + "]";
      const int j = description.FindJoint(joint);
      if (j < 0 || !description.joints[j].movable())
        g.Fail(field, "unknown movable joint '" + joint + "' in " + r.estimator_urdf);
      if (!group_of_joint.emplace(joint, group.name).second)
        g.Fail(field,
               "joint '" + joint + "' is already in group " + group_of_joint[joint] + "; expected one group per joint");
    }
    r.joint_groups.push_back(group);
  }
  for (const estimator::JointDescription& j : description.joints)
    if (j.movable() && !group_of_joint.count(j.name))
      g.Fail("", "joint '" + j.name + "' is in no group; expected every movable joint in one");
}

}  // namespace

RobotConfig LoadRobotConfig(const std::string& path) {
  const YAML::Node root = ReadRobotYaml(path);
  RobotConfig r;
  r.source = path;
  try {
    Fields f(root, path, "");
    r.name = f.String("name");
    const fs::path urdf(f.String("estimator_urdf"));
    r.estimator_urdf = (urdf.is_absolute() ? urdf : fs::path(path).parent_path() / urdf).lexically_normal().string();
    estimator::RobotDescription description;
    try {
      description = estimator::LoadRobotDescription(r.estimator_urdf);
    } catch (const estimator::DescriptionError& e) {
      f.Fail("estimator_urdf", e.what());
    }
    r.imu_frame = f.String("imu_frame");
    NeedLink(description, r, f, "imu_frame", r.imu_frame);
    r.base_link = f.String("base_link");
    NeedLink(description, r, f, "base_link", r.base_link);
    ReadFtSensorLabels(f, path, description, r);
    r.thesis_robot = f.Boolean("thesis_robot", false);
    ReadDefaultContacts(f, path, description, r);
    ReadJointGroups(f, path, description, r);
    ReadActuation(f, path, description, r);
    f.RejectUnknown();
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return r;
}

estimator::EogOptions EstimatorOptions(const RobotConfig& robot, bool fixed_base_kinematics,
                                       const Eigen::Vector3d& gravity_in_base) {
  estimator::EogOptions o;
  o.fixed_base = fixed_base_kinematics;
  o.imu_frame = robot.imu_frame;
  o.base_link = robot.base_link;
  o.gravity_in_base = gravity_in_base;
  o.default_contacts = robot.default_contacts;
  return o;
}

std::vector<std::string> Table41Sensors(const RobotConfig& robot) {
  std::vector<std::string> out;
  for (const auto& s : robot.ft_sensors) out.push_back(s.sensor);
  return out;
}

std::vector<std::string> Table41Limbs(const RobotConfig& robot) {
  std::vector<std::string> out;
  for (const auto& s : robot.ft_sensors) out.push_back(s.limb);
  return out;
}

}  // namespace forcesim::robot
