// The gravity compensator of thesis Sect. 6.3 (icub-main gravityCompensator): the joint torques
// the links' weight asks for at the current posture, tau_g = eta_hat(0, theta) (eq. 6.5), from the
// controller's own model of the robot (its URDF, built into an EOG as the estimator's) with no
// motion and gravity along the head IMU's accelerometer (a robot on its pole: along the fixed
// base's known gravity). Each joint gets the torque that holds what lies beyond it, as the
// no-contact F/T prediction's backward pass (Sect. 4.3.2.1) computes it. Allocation-free.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "estimator/eog_data.h"
#include "estimator/eog_model.h"

namespace forcesim::controllers {

class GravityCompensator {
 public:
  // joint_names: the robot's joint order (of q and of the torques). Throws std::invalid_argument
  // for a joint the model lacks.
  GravityCompensator(std::unique_ptr<estimator::EogModel> model, const std::vector<std::string>& joint_names);

  // tau_g [N m] per joint for positions q [rad] and the IMU's proper acceleration [m/s^2, IMU
  // frame] (ignored with a fixed-base model).
  const Eigen::VectorXd& Compute(const Eigen::VectorXd& q, const Eigen::Vector3d& imu_linear_acceleration);

 private:
  std::unique_ptr<estimator::EogModel> model_;
  estimator::EogMeasurements measurements_;
  estimator::EogData data_;
  std::vector<int> model_joint_;  // per robot joint
  Eigen::VectorXd torques_;
};

}  // namespace forcesim::controllers
