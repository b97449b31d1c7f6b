#include "controllers/board/motor_decoupling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace forcesim::board {

MotorDecoupling::MotorDecoupling(const actuation::ActuationParameters& nominal,
                                 const std::vector<std::string>& joint_names, const DecouplingOptions& options,
                                 const estimator::RobotDescription* nominal_urdf, double sample_time)
    : transmission_(nominal, joint_names), options_(options) {
  if (!(sample_time > 0)) throw std::invalid_argument("MotorDecoupling: expected a positive sample time");
  if (!(options.command_filter_cutoff >= 0) || !(options.coulomb_compensation >= 0) || !(options.coulomb_speed > 0))
    throw std::invalid_argument(
        "MotorDecoupling: expected command_filter_cutoff >= 0, coulomb_compensation >= 0, coulomb_speed > 0");
  if (options.command_filter_cutoff > 0)
    filter_alpha_ = sample_time / (sample_time + 1.0 / (2 * M_PI * options.command_filter_cutoff));
  const int n_m = transmission_.num_motors(), n = transmission_.num_joints();
  for (int k = 0; k < n_m; ++k) motors_.push_back(nominal.motors[transmission_.motor_parameters_index()[k]]);
  if (options.reflected_link_inertia) {
    if (!nominal_urdf)
      throw std::invalid_argument("MotorDecoupling: the reflected link inertia needs the links' model (URDF)");
    link_inertia_ = std::make_unique<estimator::JointSpaceInertia>(*nominal_urdf);
    const auto& urdf_joints = link_inertia_->joint_names();
    for (const std::string& name : joint_names) {
      const auto it = std::find(urdf_joints.begin(), urdf_joints.end(), name);
      if (it == urdf_joints.end())
        throw std::invalid_argument("MotorDecoupling: joint '" + name + "' is not in the URDF");
      urdf_joint_of_joint_.push_back(static_cast<int>(it - urdf_joints.begin()));
    }
    q_urdf_ = y_urdf_ = Eigen::VectorXd::Zero(link_inertia_->num_joints());
    M_ = Eigen::MatrixXd::Zero(link_inertia_->num_joints(), link_inertia_->num_joints());
  }
  joint_torque_ = Eigen::VectorXd::Zero(n);
  motor_torque_ = motor_acceleration_ = filtered_torque_ = Eigen::VectorXd::Zero(n_m);
}

void MotorDecoupling::Compute(const Eigen::VectorXd& y, const Eigen::VectorXd& q, const Eigen::VectorXd& shaft_speed,
                              const Eigen::VectorXd& tau_j, Eigen::VectorXd& duty) {
  // Joint-side torques the motors must supply besides their own rotors: the links' inertia
  // (eq. 5.18, I_j n^-1 T theta_m'' = I_j y) and the load (eq. 5.16).
  joint_torque_.setZero();
  if (link_inertia_) {
    for (size_t k = 0; k < urdf_joint_of_joint_.size(); ++k) {
      q_urdf_(urdf_joint_of_joint_[k]) = q(k);
      y_urdf_(urdf_joint_of_joint_[k]) = y(k);
    }
    link_inertia_->Compute(q_urdf_, M_);
    for (size_t k = 0; k < urdf_joint_of_joint_.size(); ++k)
      joint_torque_(k) = M_.row(urdf_joint_of_joint_[k]).dot(y_urdf_);
  }
  if (options_.load_torque) joint_torque_ += tau_j;
  transmission_.MotorTorquesFromJointTorques(joint_torque_, motor_torque_);  // G^-T (eq. 5.15)
  transmission_.MotorAnglesFromJointAngles(y, motor_acceleration_);          // theta_m'' = G y (eq. 5.23)
  if (duty.size() != motor_torque_.size()) duty.resize(motor_torque_.size());
  for (size_t k = 0; k < motors_.size(); ++k) {
    const actuation::BrushlessMotorParameters& m = motors_[k];
    double commanded = m.rotor_inertia * motor_acceleration_(k) + motor_torque_(k);  // from y and the load
    if (options_.command_filter_cutoff > 0) {
      filtered_torque_(k) =
          filter_started_ ? filtered_torque_(k) + filter_alpha_ * (commanded - filtered_torque_(k)) : commanded;
      commanded = filtered_torque_(k);
    }
    double coulomb = 0;
    if (options_.coulomb_compensation > 0 && m.static_friction > 0) {
      const double w = shaft_speed(k);
      const double direction = std::abs(w) >= options_.coulomb_speed ? (w > 0 ? 1.0 : -1.0)
                               : options_.coulomb_at_rest ? std::clamp(commanded / m.static_friction, -1.0, 1.0)
                                                          : 0.0;
      coulomb = options_.coulomb_compensation * m.static_friction * direction;
    }
    // eq. 5.21 solved for the voltage, then u = h V (eq. 5.25)
    const double shaft_torque = commanded + m.viscous_friction * shaft_speed(k) + coulomb;
    const double voltage = m.resistance / m.torque_constant * shaft_torque +
                           options_.back_emf_compensation * m.back_emf_constant * shaft_speed(k);
    duty(k) = m.duty_per_volt * voltage;
  }
  filter_started_ = true;
}

}  // namespace forcesim::board