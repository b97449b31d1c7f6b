#include "controllers/board/joint_torque_to_duty.h"

namespace forcesim::board {

JointTorqueToDuty::JointTorqueToDuty(const actuation::ActuationParameters& nominal,
                                     const std::vector<std::string>& joint_names)
    : transmission_(nominal, joint_names) {
  duty_per_shaft_torque_.resize(transmission_.num_motors());
  for (int k = 0; k < transmission_.num_motors(); ++k) {
    const actuation::BrushlessMotorParameters& m = nominal.motors[transmission_.motor_parameters_index()[k]];
    duty_per_shaft_torque_(k) = m.duty_per_volt * m.resistance / m.torque_constant;
  }
  tau_m_ = Eigen::VectorXd::Zero(transmission_.num_motors());
}

void JointTorqueToDuty::Convert(const Eigen::VectorXd& tau_j, Eigen::VectorXd& duty) const {
  transmission_.MotorTorquesFromJointTorques(tau_j, tau_m_);  // eq. 5.15
  duty = duty_per_shaft_torque_.cwiseProduct(tau_m_);         // h R / k_t tau_m (eq. 5.3, 5.21)
}

}  // namespace forcesim::board