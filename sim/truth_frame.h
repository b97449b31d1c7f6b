// The simulator's ground truth for one instant, kept apart from the SensorFrame: it grades
// estimates and is never an estimator input.
//
// Conventions (the one place they are written down; sim/README.md "Frames and signs" repeats them):
//  - World frame W: z up, gravity (0, 0, -9.81). Units SI.
//  - Internal wrench at a joint: exerted by the parent (proximal) link on the child (distal)
//    link and everything beyond it, torque about the joint origin, expressed in the child
//    link frame. This is MuJoCo's cfrc_int of the child body, moved and rotated.
//  - Joint torque: that internal wrench's torque along the joint axis, i.e. what a load-side
//    joint torque sensor reads = motor + passive (damping, friction) - armature * qacc
//    + limit constraint torque. Armature and damping live in joint space and are not part of
//    any link wrench.
//  - F/T truth: the noise-free reading in the sensor's own convention (as SensorFrame::ft).
//  - External wrench on a link: the sum of everything outside the robot's joints that acts
//    on it (contacts, self-contacts, pushes), expressed in W, torque about `point_world`.
//    `point_world` is the centroid of the link's contact points and push points (the point a
//    tactile skin reports); for a link with none it is the link origin and the wrench is 0.
//  - Contact force: the force that the other body exerts on `link`, in W, at `position_world`;
//    `normal_world` points from the other body into `link`.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "estimator/spatial.h"
#include "sim/sensor_frame.h"

namespace forcesim::sim {

struct ContactTruth {
  int link = -1;        // robot link touched (RobotLayout::link_names index)
  int other_link = -1;  // the other robot link for a self-contact, -1 for the environment
  Eigen::Vector3d position_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_world = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d force_on_link_world = Eigen::Vector3d::Zero();  // by the other body on `link` [N]
};

struct ExternalWrenchTruth {
  bool active = false;  // the link has contacts or pushes this instant
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_in_link = Eigen::Vector3d::Zero();
  spatial::Wrench wrench_at_point_in_world;  // on the link, torque about point_world
  int num_points = 0;                        // contact and push points that make it up
};

// The motors' exact state over the step that starts at this instant, per motor in the plant's
// order (empty with ideal joint-torque actuation). Shaft quantities are on the motor side of the
// gears; the power balance is V i = R i^2 + L i di/dt + k_omega dtheta_m i (eq. 5.2).
struct MotorTruth {
  Eigen::VectorXd shaft_angle;       // theta_m = G q_j [rad]
  Eigen::VectorXd shaft_speed;       // [rad/s]
  Eigen::VectorXd duty;              // PWM command, boards' units
  Eigen::VectorXd voltage;           // bridge voltage after saturation [V]
  Eigen::VectorXd back_emf_voltage;  // k_omega dtheta_m [V]
  Eigen::VectorXd current;           // at this instant [A]
  Eigen::VectorXd mean_current;      // over the step [A]
  Eigen::VectorXd shaft_torque;      // k_t i_mean, what the tendon applies [N m]
  Eigen::VectorXd electrical_power;  // V i_mean [W]
  Eigen::VectorXd mechanical_power;  // shaft torque * dtheta_m [W]
};

struct TruthFrame {
  double time = 0;
  Eigen::VectorXd q, dq, ddq;  // joint positions [rad], velocities [rad/s], accelerations [rad/s^2]
  // Base (root link): pose in W and twist; for a fixed base these are constant and zero.
  Eigen::Vector3d base_position_world = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_orientation_world = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_linear_velocity_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_angular_velocity_world = Eigen::Vector3d::Zero();
  sensors::ImuMeasurement imu;                // exact IMU kinematics in the IMU frame
  std::vector<ContactTruth> contacts;         // every contact that touches the robot
  std::vector<ExternalWrenchTruth> external;  // one per link (RobotLayout::link_names)
  std::vector<spatial::Wrench> joint_wrench_parent_on_child_at_joint_in_child;  // one per joint
  std::vector<spatial::Wrench> ft;  // one per F/T sensor, noise-free, sensor convention
  Eigen::VectorXd joint_torque;     // [N m], transmitted torque per joint
  // [N m] per joint: the joint-space torque of every external wrench on the robot (contacts and
  // pushes), J^T w: the torque each exerts about the joint's axis when it acts beyond the joint.
  Eigen::VectorXd external_joint_torque;
  // Pose of every link frame in W (RobotLayout::link_names order): for drawing and for
  // expressing the true external wrenches in link frames.
  std::vector<Eigen::Vector3d> link_position_world;
  std::vector<Eigen::Matrix3d> link_rotation_world;
  MotorTruth motors;
};

}  // namespace forcesim::sim
