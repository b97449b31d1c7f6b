// The project iCub as the tests use it: its robot configuration (models/icub/robot.yaml), loaded
// once, and the estimator options and URDF it names.
#pragma once

#include <string>

#include "models/robot_config/robot_config.h"

namespace forcesim::test_support {

inline const robot::RobotConfig& Icub() {
  static const robot::RobotConfig config = robot::LoadRobotConfig(robot::DefaultRobotConfigFile());
  return config;
}

inline const std::string& IcubUrdf() { return Icub().estimator_urdf; }

// Kinematics from the head IMU, or from the fixed base with gravity in the root link frame.
inline estimator::EogOptions IcubEstimatorOptions(bool fixed_base = false,
                                                  const Eigen::Vector3d& gravity_in_base = Eigen::Vector3d(0, 0,
                                                                                                           -9.81)) {
  return robot::EstimatorOptions(Icub(), fixed_base, gravity_in_base);
}

}  // namespace forcesim::test_support
