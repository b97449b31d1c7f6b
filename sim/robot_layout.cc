#include "sim/robot_layout.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "sim/files.h"

namespace forcesim::sim {
namespace {

std::string Name(const mjModel* m, int type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "";
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

MjModelPtr LoadMujocoModel(const std::string& scene_file) {
  if (scene_file.empty() || !IsRegularFile(scene_file) || !std::ifstream(scene_file))
    throw SimError(scene_file + ": file: cannot be opened; expected an MJCF scene file");
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(scene_file.c_str(), nullptr, error, sizeof(error)));
  if (!m) {
    // MuJoCo's message spans lines (element, then position): one line here
    std::string message = error;
    for (char& c : message)
      if (c == '\n') c = ' ';
    while (!message.empty() && message.back() == ' ') message.pop_back();
    throw SimError(scene_file + ": MJCF: " + message);
  }
  return m;
}

int RobotLayout::FindJoint(const std::string& name) const {
  for (int i = 0; i < num_joints(); ++i)
    if (joint_names[i] == name) return i;
  return -1;
}

int RobotLayout::FindLink(const std::string& name) const {
  for (int i = 0; i < num_links(); ++i)
    if (link_names[i] == name) return i;
  return -1;
}

int RobotLayout::FindForceTorqueSensor(const std::string& name) const {
  for (size_t i = 0; i < ft.size(); ++i)
    if (ft[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

using Fail = std::function<void(const std::string&)>;

// The IMU: the one gyro, with an accelerometer on the same site.
void FindImu(const mjModel* m, const Fail& fail, RobotLayout& layout) {
  for (int s = 0; s < m->nsensor; ++s) {
    if (m->sensor_type[s] != mjSENS_GYRO) continue;
    if (layout.imu.site >= 0) fail("<sensor>: expected exactly one <gyro> (the head IMU), found several");
    layout.imu.site = m->sensor_objid[s];
    layout.imu.gyro_adr = m->sensor_adr[s];
  }
  if (layout.imu.site < 0) fail("<sensor>: expected a <gyro> on the IMU site, found none");
  layout.imu.site_name = Name(m, mjOBJ_SITE, layout.imu.site);
  layout.imu.body = m->site_bodyid[layout.imu.site];
  for (int s = 0; s < m->nsensor; ++s) {
    if (m->sensor_type[s] == mjSENS_ACCELEROMETER && m->sensor_objid[s] == layout.imu.site)
      layout.imu.accelerometer_adr = m->sensor_adr[s];
    if (m->sensor_type[s] == mjSENS_FRAMEANGACC && m->sensor_objtype[s] == mjOBJ_SITE &&
        m->sensor_objid[s] == layout.imu.site)
      layout.imu.angular_acceleration_world_adr = m->sensor_adr[s];
  }
  if (layout.imu.accelerometer_adr < 0)
    fail("<sensor>: expected an <accelerometer> on IMU site '" + layout.imu.site_name + "'");
  if (layout.imu.angular_acceleration_world_adr < 0)
    fail("<sensor>: expected a <frameangacc objtype=\"site\" objname=\"" + layout.imu.site_name + "\">");
}

// The robot's tree: bodies below the top-level ancestor of the IMU body.
void FindLinks(const mjModel* m, RobotLayout& layout) {
  layout.root_body = m->body_rootid[layout.imu.body];
  layout.body_to_link.assign(m->nbody, -1);
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != layout.root_body) continue;
    layout.body_to_link[b] = static_cast<int>(layout.link_names.size());
    layout.link_names.push_back(Name(m, mjOBJ_BODY, b));
    layout.link_body.push_back(b);
  }
}

// Joints: an optional free joint on the root, then hinges.
void FindJoints(const mjModel* m, const Fail& fail, RobotLayout& layout) {
  for (int j = 0; j < m->njnt; ++j) {
    const int body = m->jnt_bodyid[j];
    if (layout.body_to_link[body] < 0) continue;
    const std::string name = Name(m, mjOBJ_JOINT, j);
    if (m->jnt_type[j] == mjJNT_FREE) {
      if (body != layout.root_body) fail("joint '" + name + "': a free joint is only supported on the root body");
      layout.floating_base = true;
      layout.free_joint_qpos_adr = m->jnt_qposadr[j];
      layout.free_joint_dof_adr = m->jnt_dofadr[j];
      continue;
    }
    if (m->jnt_type[j] != mjJNT_HINGE) fail("joint '" + name + "': expected hinge joints only on the robot");
    layout.joint_names.push_back(name);
    layout.joint_id.push_back(j);
    layout.joint_qpos_adr.push_back(m->jnt_qposadr[j]);
    layout.joint_dof_adr.push_back(m->jnt_dofadr[j]);
    layout.joint_body.push_back(body);
    layout.joint_actuator.push_back(-1);
    layout.joint_effort_limit.push_back(std::numeric_limits<double>::infinity());
  }
  if (layout.joint_names.empty()) fail("expected hinge joints on the robot, found none");
}

// One motor per joint, acting on the joint directly.
void FindMotors(const mjModel* m, const Fail& fail, RobotLayout& layout) {
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT) continue;
    const int j = m->actuator_trnid[2 * a];
    for (int k = 0; k < layout.num_joints(); ++k) {
      if (layout.joint_id[k] != j) continue;
      if (layout.joint_actuator[k] >= 0) fail("<actuator>: joint '" + layout.joint_names[k] + "' has two motors");
      layout.joint_actuator[k] = a;
      if (m->actuator_ctrllimited[a])
        layout.joint_effort_limit[k] =
            std::min(std::abs(m->actuator_ctrlrange[2 * a]), std::abs(m->actuator_ctrlrange[2 * a + 1]));
    }
  }
  for (int k = 0; k < layout.num_joints(); ++k)
    if (layout.joint_actuator[k] < 0) fail("<actuator>: expected a <motor joint=\"" + layout.joint_names[k] + "\">");
}

// F/T sensors: <ft>_force and <ft>_torque on one site, direction in custom text.
void FindForceTorqueSensors(const mjModel* m, const Fail& fail, RobotLayout& layout) {
  for (int s = 0; s < m->nsensor; ++s) {
    if (m->sensor_type[s] != mjSENS_FORCE) continue;
    const std::string force_name = Name(m, mjOBJ_SENSOR, s);
    if (!EndsWith(force_name, "_force")) fail("<force name=\"" + force_name + "\">: expected a name ending in _force");
    ForceTorqueSensorLayout ft;
    ft.name = force_name.substr(0, force_name.size() - 6);
    ft.site = m->sensor_objid[s];
    ft.body = m->site_bodyid[ft.site];
    ft.force_adr = m->sensor_adr[s];
    const int torque = mj_name2id(m, mjOBJ_SENSOR, (ft.name + "_torque").c_str());
    if (torque < 0 || m->sensor_type[torque] != mjSENS_TORQUE || m->sensor_objid[torque] != ft.site)
      fail("<sensor>: expected <torque name=\"" + ft.name + "_torque\"> on the site of " + force_name);
    ft.torque_adr = m->sensor_adr[torque];
    const int text = mj_name2id(m, mjOBJ_TEXT, ("ft_measure_direction:" + ft.name).c_str());
    if (text < 0)
      fail("<custom>: expected <text name=\"ft_measure_direction:" + ft.name +
           "\"> (child_to_parent or parent_to_child)");
    std::string direction(m->text_data + m->text_adr[text], m->text_size[text]);
    direction = direction.c_str();  // drop the terminating zero MuJoCo may count
    if (!spatial::ParseFtMeasureDirection(direction, ft.direction))
      fail("<text name=\"ft_measure_direction:" + ft.name + "\">: expected child_to_parent or parent_to_child, got '" +
           direction + "'");
    if (layout.body_to_link[ft.body] < 0) fail("F/T sensor '" + ft.name + "': its site is not on the robot");
    layout.ft.push_back(ft);
  }
}

}  // namespace

RobotLayout DiscoverRobotLayout(const mjModel* m, const std::string& scene_file) {
  RobotLayout layout;
  layout.scene_file = scene_file;
  layout.timestep = m->opt.timestep;
  for (int k = 0; k < m->nkey; ++k) layout.keyframe_names.push_back(Name(m, mjOBJ_KEY, k));
  const Fail fail = [&](const std::string& what) { throw SimError(scene_file + ": " + what); };
  FindImu(m, fail, layout);
  FindLinks(m, layout);
  FindJoints(m, fail, layout);
  FindMotors(m, fail, layout);
  FindForceTorqueSensors(m, fail, layout);
  return layout;
}

RobotLayout LoadSceneLayout(const std::string& scene_file) {
  const MjModelPtr model = LoadMujocoModel(scene_file);
  return DiscoverRobotLayout(model.get(), scene_file);
}

}  // namespace forcesim::sim
