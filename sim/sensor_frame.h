// What the real robot's software receives each tick, and nothing else: the proximal F/T
// sensors, the head IMU, the joint encoders and the tactile skin's contact locations.
// No MuJoCo types here; sizes are fixed by the RobotLayout when the simulator is built.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "estimator/spatial.h"

namespace forcesim::sensors {

// One tactile-skin report: where a link is touched, never how hard.
struct SkinContact {
  int link = -1;                                               // RobotLayout::link_names index
  Eigen::Vector3d centroid_in_link = Eigen::Vector3d::Zero();  // contact centroid in the link frame [m]
  int num_points = 0;                                          // contact points in the patch
};

struct ImuMeasurement {
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      // [rad/s], IMU frame
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();   // [m/s^2], IMU frame, proper acceleration
                                                                   // (includes gravity: +9.81 up at rest)
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  // [rad/s^2], IMU frame; zero when the
                                                                   // noise settings say the IMU lacks it
  bool has_angular_acceleration = true;
};

// When each channel's value was sampled [s], as the robot's bus stamps it (YARP's envelope):
// the frame's time for a value received this tick, an earlier one for a value held because its
// frame was lost (sim/sensor_faults.h: dropout, burst_loss). The software sees a channel go stale.
struct SampleTimes {
  std::vector<double> ft;  // per F/T sensor
  double imu = 0;
  Eigen::VectorXd joints;  // per joint encoder
  Eigen::VectorXd motors;  // per motor encoder (with the motors in the loop)
};

struct SensorFrame {
  double time = 0;  // [s], the instant all fields describe
  // One per F/T sensor, RobotLayout::ft order, in the sensor's own convention as its URDF
  // declares it (iCub: child_to_parent, i.e. the wrench the distal part exerts on the
  // proximal part), expressed in the sensor frame, torque about the sensor origin.
  std::vector<spatial::Wrench> ft;
  ImuMeasurement imu;
  Eigen::VectorXd joint_positions;  // encoders [rad], RobotLayout::joint_names order
  std::vector<SkinContact> skin;    // one entry per link in contact (capacity reserved once)
  // With the motors in the loop (empty otherwise), per motor in the plant's order: the hall
  // encoders' shaft angle [rad at the motor shaft] and the measured current [A].
  Eigen::VectorXd motor_positions;
  Eigen::VectorXd motor_currents;
  SampleTimes sampled_at;
};

}  // namespace forcesim::sensors