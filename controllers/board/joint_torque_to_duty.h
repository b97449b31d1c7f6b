// From desired joint torques to the PWM duty of the motors, with the controller's own nominal
// copy of the transmission and motor parameters (not the plant's): the shaft torques through the
// coupling (tau_m = G^-T tau_j, eq. 5.15), the current they need (i = tau_m / k_t, eq. 5.3) and
// the voltage that drives it at steady state with the inductance and the back-EMF neglected
// (V = R i, eq. 5.21 without the k_omega term, as the thesis' simplified boards), in the boards'
// units (duty = h V). The back-EMF is left to the plant: it damps the joints as on the robot.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/actuation_parameters.h"
#include "sim/transmission.h"

namespace forcesim::board {

class JointTorqueToDuty {
 public:
  // joint_names: the robot's joint order. Throws std::invalid_argument as sim::Transmission.
  JointTorqueToDuty(const actuation::ActuationParameters& nominal, const std::vector<std::string>& joint_names);

  // duty per motor (Transmission motor order) for joint torques tau_j [N m]. Allocation-free.
  void Convert(const Eigen::VectorXd& tau_j, Eigen::VectorXd& duty) const;
  int num_motors() const { return transmission_.num_motors(); }

 private:
  actuation::Transmission transmission_;
  Eigen::VectorXd duty_per_shaft_torque_;  // h R / k_t per motor
  mutable Eigen::VectorXd tau_m_;
};

}  // namespace forcesim::board