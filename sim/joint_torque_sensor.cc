#include "sim/joint_torque_sensor.h"

#include <algorithm>

namespace forcesim::sim {

JointTorqueSensors::JointTorqueSensors(const JointTorqueSensorSettings& settings, const RobotLayout& layout)
    : settings_(settings) {
  for (const std::string& name : settings.joints) {
    const auto it = std::find(layout.joint_names.begin(), layout.joint_names.end(), name);
    if (it == layout.joint_names.end())
      throw SimError("joint torque sensors: joints: unknown robot joint '" + name + "'");
    joints_.push_back(static_cast<int>(it - layout.joint_names.begin()));
  }
  offsets_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints_.size()));
  Reset();
}

void JointTorqueSensors::Reset() {
  generator_.seed(settings_.seed);
  normal_.reset();
  for (Eigen::Index k = 0; k < offsets_.size(); ++k) offsets_(k) = settings_.offset_sigma * normal_(generator_);
}

void JointTorqueSensors::Read(const TruthFrame& truth, Eigen::VectorXd& torques) {
  torques.resize(static_cast<Eigen::Index>(joints_.size()));
  for (size_t k = 0; k < joints_.size(); ++k)
    torques(k) = truth.joint_torque(joints_[k]) + offsets_(k) + settings_.sigma * normal_(generator_);
}

}  // namespace forcesim::sim
