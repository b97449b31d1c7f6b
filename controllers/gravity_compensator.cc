#include "controllers/gravity_compensator.h"

#include <stdexcept>

#include "estimator/ft_prediction.h"
#include "estimator/kinematic_pass.h"
#include "estimator/wrench_pass.h"

namespace forcesim::controllers {

GravityCompensator::GravityCompensator(std::unique_ptr<estimator::EogModel> model,
                                       const std::vector<std::string>& joint_names)
    : model_(std::move(model)), measurements_(*model_), data_(*model_) {
  for (const std::string& name : joint_names) {
    const int j = model_->FindJoint(name);
    if (j < 0)
      throw std::invalid_argument("GravityCompensator: joint '" + name + "' is not in " + model_->source_file());
    model_joint_.push_back(j);
  }
  torques_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joint_names.size()));
  // no motion, no contact, nothing measured: only the links' weight
  measurements_.dq.setZero();
  measurements_.ddq.setZero();
  measurements_.contacts.clear();
}

const Eigen::VectorXd& GravityCompensator::Compute(const Eigen::VectorXd& q,
                                                   const Eigen::Vector3d& imu_linear_acceleration) {
  for (size_t k = 0; k < model_joint_.size(); ++k) measurements_.q(model_joint_[k]) = q(k);
  measurements_.imu_angular_velocity.setZero();
  measurements_.imu_angular_acceleration.setZero();
  measurements_.imu_linear_acceleration = imu_linear_acceleration;  // at rest: -g in the IMU frame
  // eq. 6.5: the kinematics of a still robot, the momentum rates (weights only), and the backward
  // pass of the whole tree as without contacts
  estimator::ComputeKinematics(*model_, measurements_, data_);
  estimator::ComputeWrenches(*model_, measurements_, data_);
  estimator::PredictForceTorque(*model_, data_);
  for (size_t k = 0; k < model_joint_.size(); ++k) {
    const int e = model_->joint_edges()[model_joint_[k]];
    const estimator::EogEdge& edge = model_->edges()[e];
    torques_(k) = edge.axis_in_child.dot(data_.predicted_wrench_parent_on_node[edge.child_node].torque);
  }
  return torques_;
}

}  // namespace forcesim::controllers
