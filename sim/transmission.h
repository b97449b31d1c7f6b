// The transmission of the whole robot as one linear map between joint and motor spaces, built
// once from the actuation parameters and a joint order (thesis Sect. 5.1.1, conventions in
// actuation_parameters.h):
//   theta_m = G q_j          (eq. 5.8/5.9, G = N J2M, motors x joints)
//   tau_j   = G^T tau_m      (eq. 5.14)
//   I_r     = G^T I_m G      (eq. 5.18, the rotor inertia felt at the joints)
//   D_r     = G^T D_m G      (the rotor's viscous friction felt at the joints)
// Each motor drives only the joints of its transmission, so G is block-sparse; the blocks are
// kept with their joint indices for allocation-free per-tick products.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/actuation_parameters.h"

namespace forcesim::actuation {

class Transmission {
 public:
  // joint_names: the joint order of q_j (e.g. RobotLayout::joint_names). Throws
  // std::invalid_argument naming the transmission and what is wrong: an unknown joint or motor, a
  // joint or motor in two transmissions, a joint in none, a non-square or singular coupling
  // (|det| < 1e-9), a gear ratio that is not positive.
  Transmission(const ActuationParameters& parameters, const std::vector<std::string>& joint_names);

  int num_joints() const { return num_joints_; }
  int num_motors() const { return static_cast<int>(motor_of_column_.size()); }
  // Motor order: transmissions in order, each its motors in column order.
  const std::vector<int>& motor_parameters_index() const { return motor_of_column_; }
  const Eigen::MatrixXd& joint_to_motor() const { return G_; }  // G (motors x joints), dense copy

  // theta_m = G q_j. Allocation-free.
  void MotorAnglesFromJointAngles(const Eigen::VectorXd& q_j, Eigen::VectorXd& theta_m) const;
  // q_j = G^-1 theta_m (per block): the joint angles the motor encoders imply. Allocation-free.
  void JointAnglesFromMotorAngles(const Eigen::VectorXd& theta_m, Eigen::VectorXd& q_j) const;
  // tau_j = G^T tau_m. Allocation-free.
  void JointTorquesFromMotorTorques(const Eigen::VectorXd& tau_m, Eigen::VectorXd& tau_j) const;
  // The shaft torques that give joint torques tau_j: tau_m = G^-T tau_j (per block). Allocation-free.
  void MotorTorquesFromJointTorques(const Eigen::VectorXd& tau_j, Eigen::VectorXd& tau_m) const;
  // G^T diag(d) G for a per-motor diagonal d (I_m or D_m) (joints x joints).
  Eigen::MatrixXd ReflectedDiagonal(const Eigen::VectorXd& per_motor) const;

  struct Block {
    std::vector<int> joints;              // indices into q_j
    int first_motor = 0;                  // its motors are first_motor .. first_motor + joints.size() - 1
    Eigen::MatrixXd G;                    // N J2M of this block
    Eigen::MatrixXd G_inverse_transpose;  // G^-T = N^-1 M2J^T
  };
  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  int num_joints_ = 0;
  std::vector<Block> blocks_;
  std::vector<int> motor_of_column_;
  Eigen::MatrixXd G_;
};

}  // namespace forcesim::actuation