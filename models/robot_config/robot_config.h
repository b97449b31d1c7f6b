// A robot's configuration as data (models/<robot>/robot.yaml): what the estimator, the
// controllers, the runner and the benchmarks need to know about one robot beyond its URDF and
// MJCF — kinematic sources, default contact points, F/T sensors with their Table 4.1 labels,
// joint groups and the estimator's default URDF. Loaded once and immutable.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "estimator/eog_model.h"
#include "models/robot_config/input_error.h"
#include "sim/actuation_parameters.h"

namespace forcesim::robot {

struct RobotConfig {
  struct ForceTorqueSensorLabel {
    std::string sensor;  // URDF F/T sensor name
    std::string limb;    // its row label in the thesis' Table 4.1 ("right arm", ...)
  };
  struct JointGroup {
    std::string name;                 // e.g. left_arm
    std::vector<std::string> joints;  // URDF joint names
  };

  std::string source;  // the file it was read from
  std::string name;
  std::string estimator_urdf;                      // resolved path
  std::string imu_frame;                           // floating base: the IMU link
  std::string base_link;                           // fixed base: the grounded link
  std::vector<ForceTorqueSensorLabel> ft_sensors;  // Table 4.1 row order
  // The robot of Fumagalli's thesis (thesis_robot: true): the graded F/T prediction tables print
  // the thesis' Table 4.1 row beside each sensor of the same limb. Other robots' sensors share
  // the limb labels but not the robot, its sensors or its experiment.
  bool thesis_robot = false;
  std::vector<estimator::DefaultContact> default_contacts;
  std::vector<JointGroup> joint_groups;  // every movable URDF joint in exactly one
  // Motors and transmissions (every movable joint in exactly one transmission), checked by
  // building a sim::Transmission on the URDF's joints.
  actuation::ActuationParameters actuation;
  // Non-empty for a robot without motors (ideal_actuation: the reason no source gives them; or
  // none of the motor fields, a configuration for the estimator alone, as offline mode needs):
  // ideal joint torques only, `actuation` empty.
  std::string ideal_actuation_reason;
  bool has_motors() const { return ideal_actuation_reason.empty(); }

  // The group of that name, or nullptr.
  const JointGroup* FindJointGroup(const std::string& group) const;
  // "torso, head, ..." for error messages.
  std::string JointGroupNames() const;
};

// The project's iCub configuration: models/icub/robot.yaml.
std::string DefaultRobotConfigFile();

// Loads and checks a robot configuration: every name it gives (IMU frame, base link, F/T
// sensors, contact links, joints) must be in its estimator URDF, every movable joint in exactly
// one group and one transmission, every coupling invertible and every motor type defined with
// positive electrical parameters. Throws InputError "<file>: <field>: <expectation>".
RobotConfig LoadRobotConfig(const std::string& path);

// The estimator options of this robot: kinematics from the IMU, or from the fixed base with
// `gravity_in_base` (gravity in the base link frame [m/s^2]); its default contact points.
estimator::EogOptions EstimatorOptions(const RobotConfig& robot, bool fixed_base_kinematics,
                                       const Eigen::Vector3d& gravity_in_base = Eigen::Vector3d(0, 0, -9.81));

// The F/T sensor names in Table 4.1 order, and their limb labels.
std::vector<std::string> Table41Sensors(const RobotConfig& robot);
std::vector<std::string> Table41Limbs(const RobotConfig& robot);

}  // namespace forcesim::robot
