// Where the robot's joints, links, motors and sensors live inside a compiled MuJoCo model.
// Discovered once when a scene is loaded; immutable afterwards. Every per-tick array of the
// simulator (SensorFrame, TruthFrame, commands) is indexed in the orders defined here.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "estimator/spatial.h"

namespace forcesim::sim {

// A scene, model or simulation problem; what() names the file or time, the element and
// what was expected.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Loads an MJCF scene; throws SimError with MuJoCo's message (which names the element).
MjModelPtr LoadMujocoModel(const std::string& scene_file);

struct ForceTorqueSensorLayout {
  std::string name;
  int site = -1;
  int body = -1;       // the distal body of the split link
  int force_adr = -1;  // sensordata addresses
  int torque_adr = -1;
  // MuJoCo's force/torque sensors report the wrench of the parent on the child; the reading is
  // converted to this direction by FtReadingFromParentOnChild.
  spatial::FtMeasureDirection direction = spatial::FtMeasureDirection::kChildToParent;
};

struct ImuLayout {
  std::string site_name;
  int site = -1;
  int body = -1;
  int gyro_adr = -1;
  int accelerometer_adr = -1;
  int angular_acceleration_world_adr = -1;  // frameangacc (world frame)
};

struct RobotLayout {
  std::string scene_file;
  double timestep = 0;                      // [s]
  std::vector<std::string> keyframe_names;  // the scene's <key> names
  int root_body = -1;                       // the robot's root link
  bool floating_base = false;
  int free_joint_qpos_adr = -1;
  int free_joint_dof_adr = -1;

  // Robot links = bodies of the robot's tree; RobotLayout index -> MuJoCo body id.
  std::vector<std::string> link_names;
  std::vector<int> link_body;
  std::vector<int> body_to_link;  // MuJoCo body id -> link index, -1 outside the robot

  // Hinge joints in qpos order.
  std::vector<std::string> joint_names;
  std::vector<int> joint_id, joint_qpos_adr, joint_dof_adr, joint_body, joint_actuator;
  std::vector<double> joint_effort_limit;  // [N m], +inf when unlimited

  std::vector<ForceTorqueSensorLayout> ft;
  ImuLayout imu;

  int num_joints() const { return static_cast<int>(joint_names.size()); }
  int num_links() const { return static_cast<int>(link_names.size()); }
  int FindJoint(const std::string& name) const;  // -1 when unknown
  int FindLink(const std::string& name) const;
  int FindForceTorqueSensor(const std::string& name) const;
};

// Finds the robot in `m`: the tree that holds the IMU site (the single gyro sensor), its
// hinge joints and their motors, the F/T sensors (a force and a torque sensor on one site,
// named <ft>_force and <ft>_torque, with custom text ft_measure_direction:<ft>).
// Throws SimError naming what is missing.
RobotLayout DiscoverRobotLayout(const mjModel* m, const std::string& scene_file);

// Loads a scene and discovers its robot, for checking names before a run (throws SimError).
RobotLayout LoadSceneLayout(const std::string& scene_file);

}  // namespace forcesim::sim
