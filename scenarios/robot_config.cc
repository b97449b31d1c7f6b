#include "scenarios/robot_config.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "estimator/robot_description.h"
#include "scenarios/yaml_fields.h"

namespace forcesim::scenarios {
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

std::string DefaultRobotConfigFile() { return (fs::path(FORCESIM_MODELS_DIR) / "icub" / "robot.yaml").string(); }

RobotConfig LoadRobotConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": file: cannot be opened; expected a robot configuration YAML file");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ": line " + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw ScenarioError(path + ": document: empty; expected a robot configuration map");

  RobotConfig r;
  r.source = path;
  try {
    Fields f(root, path, "");
    r.name = f.String("name");
    const fs::path urdf(f.String("estimator_urdf"));
    r.estimator_urdf = (urdf.is_absolute() ? urdf : fs::path(path).parent_path() / urdf).lexically_normal().string();
    RobotDescription description;
    try {
      description = LoadRobotDescription(r.estimator_urdf);
    } catch (const DescriptionError& e) {
      f.Fail("estimator_urdf", e.what());
    }
    auto need_link = [&](Fields& fields, const std::string& key, const std::string& link) {
      if (description.FindLink(link) < 0) fields.Fail(key, "unknown link '" + link + "' in " + r.estimator_urdf);
    };
    r.imu_frame = f.String("imu_frame");
    need_link(f, "imu_frame", r.imu_frame);
    r.base_link = f.String("base_link");
    need_link(f, "base_link", r.base_link);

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

    const YAML::Node contacts = f.Node("default_contacts");
    if (!contacts || !contacts.IsSequence()) f.Fail("default_contacts", "expected a list of {link, point}");
    for (size_t i = 0; i < contacts.size(); ++i) {
      Fields c(contacts[i], path, "default_contacts[" + std::to_string(i) + "]");
      estimator::DefaultContact d;
      d.link = c.String("link");
      need_link(c, "link", d.link);
      d.point_in_link = c.Vector3("point", Eigen::Vector3d::Zero());
      c.RejectUnknown();
      r.default_contacts.push_back(d);
    }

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
        if (j < 0 || !description.joints[j].movable()) g.Fail(field, "unknown movable joint '" + joint + "' in " + r.estimator_urdf);
        if (!group_of_joint.emplace(joint, group.name).second)
          g.Fail(field, "joint '" + joint + "' is already in group " + group_of_joint[joint] + "; expected one group per joint");
      }
      r.joint_groups.push_back(group);
    }
    for (const JointDescription& j : description.joints)
      if (j.movable() && !group_of_joint.count(j.name)) g.Fail("", "joint '" + j.name + "' is in no group; expected every movable joint in one");
    f.RejectUnknown();
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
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

}  // namespace forcesim::scenarios
