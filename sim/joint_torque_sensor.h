// Load-side joint torque sensors, as the iCub v2.0 shoulder and elbow had (thesis Sect. 6.2.1,
// Fig. 6.6: strain gauges on shoulder pitch, roll and the elbow): each reads the torque the
// transmission delivers to its joint (the truth's joint_torque), plus an offset drawn once at
// start-up and white noise, both seeded. The thesis gives neither the offset nor the noise of
// those sensors: both are settings (no source).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sim/robot_layout.h"
#include "sim/truth_frame.h"

namespace forcesim::sim {

struct JointTorqueSensorSettings {
  std::vector<std::string> joints;  // the joints that have a sensor
  double sigma = 0;                 // white noise [N m]
  double offset_sigma = 0;          // spread of the start-up offsets [N m]
  uint64_t seed = 1;
};

class JointTorqueSensors {
 public:
  // Throws SimError naming a joint the layout lacks.
  JointTorqueSensors(const JointTorqueSensorSettings& settings, const RobotLayout& layout);
  // Draws the offsets again and restarts the noise.
  void Reset();
  // One reading per sensor, settings().joints order [N m].
  void Read(const TruthFrame& truth, Eigen::VectorXd& torques);
  const std::vector<int>& joints() const { return joints_; }   // robot joint indices
  const Eigen::VectorXd& offsets() const { return offsets_; }  // [N m]
  const JointTorqueSensorSettings& settings() const { return settings_; }

 private:
  JointTorqueSensorSettings settings_;
  std::vector<int> joints_;
  Eigen::VectorXd offsets_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace forcesim::sim
