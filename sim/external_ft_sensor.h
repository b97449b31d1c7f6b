// A 6-axis F/T sensor outside the robot, between an object and the link it pushes (thesis Sect.
// 4.3.2.2: on the palm of the left hand, the ground truth of the applied wrench): it reads the
// wrench the object applies on the link, about the sensor's point, in the link frame, with its
// own seeded noise. The thesis does not name that sensor; its noise is a setting.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>

#include "sim/robot_layout.h"
#include "sim/truth_frame.h"

namespace forcesim::sim {

struct ExternalForceTorqueSensorSettings {
  std::string link;                                         // the link the object pushes
  Eigen::Vector3d point_in_link = Eigen::Vector3d::Zero();  // the sensor's point [m]
  double force_sigma = 0, torque_sigma = 0;                 // white noise per axis [N], [N m]
  uint64_t seed = 1;
};

class ExternalForceTorqueSensor {
 public:
  // Throws SimError for a link the layout lacks.
  ExternalForceTorqueSensor(const ExternalForceTorqueSensorSettings& settings, const RobotLayout& layout);
  void Reset();
  // Whether anything acts on the link at this instant, and the reading (zero plus noise when not).
  bool Read(const TruthFrame& truth, spatial::Wrench& wrench_at_point_in_link);
  // The same without the noise (for grading).
  spatial::Wrench TrueWrench(const TruthFrame& truth) const;
  int link() const { return link_; }
  const ExternalForceTorqueSensorSettings& settings() const { return settings_; }

 private:
  ExternalForceTorqueSensorSettings settings_;
  int link_ = -1;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace forcesim::sim
