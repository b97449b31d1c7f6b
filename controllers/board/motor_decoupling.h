// The decoupled control input of thesis Sect. 5.2 (eq. 5.20-5.25, the shoulder's eq. 5.44-5.46):
// the PWM duty per motor that makes the joints accelerate as theta_j'' = y (eq. 5.24) through the
// coupled transmissions, from the controller's own nominal copy of the motors, gears and links.
//
// From the motor side of eq. 5.18 with the inductance neglected (eq. 5.21), theta_m = G q_j:
//   V = (R / k_t) [ I_m G y + D_m theta_m' + G^-T (I_j(q) y + tau_j) ] + c k_omega theta_m',
//   u = h V,
// i.e. u = I_U y + D_U theta_m' + T_tau tau_j with I_U = h R/k_t (I_m G + G^-T I_j), D_U =
// h (R D_m / k_t + c k_omega), T_tau = h R/k_t G^-T. (The thesis prints (D_m + k_omega) in D_U,
// eq. 5.22 and 5.46; the back-EMF enters the voltage as k_omega theta_m' and the viscous friction as
// R D_m / k_t theta_m', which is what is implemented.) Options, as the real robot ran (Sect. 5.2.5):
//   c, the back-EMF compensation: 1 full, 0 off, or any scale;
//   the reflected link inertia G^-T I_j(q) y on or off (off on the robot: I_m N^2 dominates);
//   the load term T_tau tau_j on or off (off on the robot: model errors defeated it).
// And the boards' firmware around it (icub-firmware: the DSP boards filter the PID output, then
// decouple, then add back-EMF and friction compensation; the Ethernet boards' Pid.c adds the
// Coulomb term after the filter too):
//   an optional first-order low-pass on the commanded shaft torque (the part from y and the load),
//   alpha = dt / (dt + 1 / (2 pi f_c)), f_c = command_filter_cutoff (the boards' filterType: 3 Hz);
//   Coulomb compensation: + c_f tau_s d per motor, tau_s the nominal static friction, d the
//   direction of motion: sign(theta_m') when |theta_m'| >= coulomb_speed (Pid.c's velocityThres;
//   nothing below it, as the firmware), or, with coulomb_at_rest, below it the commanded shaft
//   torque over tau_s clamped to [-1, 1] (not the firmware's: a stalled joint that the law pushes
//   gets the breakaway torque it needs, with no jump at zero). The 2010 boards of the thesis had no
//   Coulomb compensation (added to the DSP firmware in 2015), hence c_f = 0 by default.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "estimator/joint_space_inertia.h"
#include "sim/actuation_parameters.h"
#include "sim/transmission.h"

namespace forcesim::board {

struct DecouplingOptions {
  double back_emf_compensation = 1.0;  // c
  // The shaft speeds come from the motor hall encoders as the boards' derivative over this many
  // samples (one hall tick at 1 kHz is 131 rad/s at the shaft; 10 samples bring it to 13 rad/s).
  int shaft_speed_samples = 10;
  bool reflected_link_inertia = false;
  bool load_torque = false;
  double command_filter_cutoff = 0;  // [Hz]; 0: no filter
  double coulomb_compensation = 0;   // c_f: 0 off, 1 the nominal static friction
  double coulomb_speed = 15;         // [rad/s] shaft speed from which the sign of the speed decides
                                     // (above the 13 rad/s resolution of the hall derivative)
  bool coulomb_at_rest = false;      // below coulomb_speed: follow the command (true) or nothing
};

class MotorDecoupling {
 public:
  // joint_names: the robot's joint order (the order of y, q, tau_j). nominal_urdf: the links'
  // model, needed only with reflected_link_inertia (may be null otherwise). Throws
  // std::invalid_argument for a bad transmission or a joint the URDF lacks.
  // sample_time: the period of Compute() calls (the filter's step).
  MotorDecoupling(const actuation::ActuationParameters& nominal, const std::vector<std::string>& joint_names,
                  const DecouplingOptions& options, const estimator::RobotDescription* nominal_urdf = nullptr,
                  double sample_time = 1e-3);
  // Forgets the command filter's state.
  void Reset() { filter_started_ = false; }

  // duty per motor (Transmission motor order) for joint accelerations y [rad/s^2] at positions q
  // [rad], shaft speeds theta_m' [rad/s] and load torques tau_j [N m] (used with load_torque).
  // Allocation-free.
  void Compute(const Eigen::VectorXd& y, const Eigen::VectorXd& q, const Eigen::VectorXd& shaft_speed,
               const Eigen::VectorXd& tau_j, Eigen::VectorXd& duty);

  const actuation::Transmission& transmission() const { return transmission_; }
  const DecouplingOptions& options() const { return options_; }

 private:
  actuation::Transmission transmission_;
  DecouplingOptions options_;
  std::vector<actuation::BrushlessMotorParameters> motors_;  // transmission order
  std::unique_ptr<estimator::JointSpaceInertia> link_inertia_;
  std::vector<int> urdf_joint_of_joint_;
  Eigen::VectorXd q_urdf_, y_urdf_, joint_torque_, motor_torque_, motor_acceleration_, filtered_torque_;
  double filter_alpha_ = 1;
  bool filter_started_ = false;
  Eigen::MatrixXd M_;
};

}  // namespace forcesim::board