#include "sim/transmission.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace forcesim::actuation {

Transmission::Transmission(const ActuationParameters& parameters, const std::vector<std::string>& joint_names)
    : num_joints_(static_cast<int>(joint_names.size())) {
  std::vector<std::string> owner(joint_names.size());
  std::vector<std::string> motor_owner(parameters.motors.size());
  for (const TransmissionParameters& t : parameters.transmissions) {
    auto fail = [&](const std::string& what) { throw std::invalid_argument("transmission '" + t.name + "': " + what); };
    const int n = static_cast<int>(t.joints.size());
    if (n == 0) fail("expected at least one joint");
    if (static_cast<int>(t.motors.size()) != n)
      fail("expected as many motors as joints (" + std::to_string(n) + "), got " + std::to_string(t.motors.size()));
    if (t.motor_to_joint.rows() != n || t.motor_to_joint.cols() != n)
      fail("expected a " + std::to_string(n) + "x" + std::to_string(n) + " coupling matrix, got " +
           std::to_string(t.motor_to_joint.rows()) + "x" + std::to_string(t.motor_to_joint.cols()));
    if (!t.motor_to_joint.allFinite()) fail("coupling matrix: expected finite numbers");
    const double det = t.motor_to_joint.determinant();
    if (!(std::abs(det) > 1e-9))
      fail("coupling matrix is singular (det " + std::to_string(det) + "); expected invertible");
    if (t.gear_ratio.size() != n) fail("expected one gear ratio per motor");
    Block block;
    block.first_motor = static_cast<int>(motor_of_column_.size());
    for (int k = 0; k < n; ++k) {
      const auto it = std::find(joint_names.begin(), joint_names.end(), t.joints[k]);
      if (it == joint_names.end()) fail("unknown joint '" + t.joints[k] + "'");
      const int j = static_cast<int>(it - joint_names.begin());
      if (!owner[j].empty()) fail("joint '" + t.joints[k] + "' is already driven by transmission '" + owner[j] + "'");
      owner[j] = t.name;
      block.joints.push_back(j);
      const int m = parameters.FindMotor(t.motors[k]);
      if (m < 0) fail("motor '" + t.motors[k] + "' has no parameters");
      if (!motor_owner[m].empty())
        fail("motor '" + t.motors[k] + "' is already in transmission '" + motor_owner[m] + "'");
      motor_owner[m] = t.name;
      motor_of_column_.push_back(m);
      if (!(t.gear_ratio(k) > 0)) fail("gear ratio of motor '" + t.motors[k] + "': expected > 0");
    }
    // G = N J2M, J2M = M2J^-1 (eq. 5.10)
    block.G = t.gear_ratio.asDiagonal() * t.motor_to_joint.inverse();
    block.G_inverse_transpose = (t.motor_to_joint * t.gear_ratio.cwiseInverse().asDiagonal()).transpose();
    blocks_.push_back(block);
  }
  for (size_t j = 0; j < joint_names.size(); ++j)
    if (owner[j].empty()) throw std::invalid_argument("joint '" + joint_names[j] + "' is in no transmission");
  G_ = Eigen::MatrixXd::Zero(num_motors(), num_joints_);
  for (const Block& b : blocks_)
    for (size_t r = 0; r < b.joints.size(); ++r)
      for (size_t c = 0; c < b.joints.size(); ++c) G_(b.first_motor + r, b.joints[c]) = b.G(r, c);
}

void Transmission::MotorAnglesFromJointAngles(const Eigen::VectorXd& q_j, Eigen::VectorXd& theta_m) const {
  for (const Block& b : blocks_)
    for (size_t r = 0; r < b.joints.size(); ++r) {
      double sum = 0;
      for (size_t c = 0; c < b.joints.size(); ++c) sum += b.G(r, c) * q_j(b.joints[c]);
      theta_m(b.first_motor + r) = sum;
    }
}

void Transmission::JointAnglesFromMotorAngles(const Eigen::VectorXd& theta_m, Eigen::VectorXd& q_j) const {
  for (const Block& b : blocks_)
    for (size_t c = 0; c < b.joints.size(); ++c) {
      double sum = 0;  // (G^-1)(c, r) = (G^-T)(r, c)
      for (size_t r = 0; r < b.joints.size(); ++r) sum += b.G_inverse_transpose(r, c) * theta_m(b.first_motor + r);
      q_j(b.joints[c]) = sum;
    }
}

void Transmission::JointTorquesFromMotorTorques(const Eigen::VectorXd& tau_m, Eigen::VectorXd& tau_j) const {
  for (const Block& b : blocks_)
    for (size_t c = 0; c < b.joints.size(); ++c) {
      double sum = 0;
      for (size_t r = 0; r < b.joints.size(); ++r) sum += b.G(r, c) * tau_m(b.first_motor + r);
      tau_j(b.joints[c]) = sum;
    }
}

void Transmission::MotorTorquesFromJointTorques(const Eigen::VectorXd& tau_j, Eigen::VectorXd& tau_m) const {
  for (const Block& b : blocks_)
    for (size_t r = 0; r < b.joints.size(); ++r) {
      double sum = 0;
      for (size_t c = 0; c < b.joints.size(); ++c) sum += b.G_inverse_transpose(r, c) * tau_j(b.joints[c]);
      tau_m(b.first_motor + r) = sum;
    }
}

Eigen::MatrixXd Transmission::ReflectedDiagonal(const Eigen::VectorXd& per_motor) const {
  return G_.transpose() * per_motor.asDiagonal() * G_;
}

}  // namespace forcesim::actuation