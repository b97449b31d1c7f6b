// The motor side of the simulated iCub: per motor its electrics (brushless_motor.h) driven by a
// PWM duty, the transmission to the joints (one fixed tendon per motor in the MJCF: length =
// shaft angle G_k q_j, force = shaft torque applied as G_k^T tau_m, eq. 5.14; tendon damping and
// frictionloss = the motor's viscous and static friction) and its rotor inertia reflected
// through the coupling (eq. 5.18).
//
// The reflected rotor inertia I_r = G^T I_m G is exact, not an approximation: its diagonal is
// each hinge's armature, and its off-diagonal part (the couplings of the shoulder, torso and
// wrist) is added to MuJoCo's joint-space inertia after mj_fwdPosition, before the dynamics
// use it; coupled joints lie on one kinematic chain, so the entries exist in MuJoCo's sparse
// mass matrix. MuJoCo 2.2.2 has no tendon armature, and rotor bodies tied by equality
// constraints would be soft; this is the rigid transmission of eq. 5.12.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "sim/actuation_parameters.h"
#include "sim/robot_layout.h"
#include "sim/transmission.h"

namespace forcesim::sim {

class MotorPlant {
 public:
  // Finds one tendon and one tendon motor per motor of `parameters` in `m`, checks that their
  // coefficients are G's, and writes the plant's friction and reflected armature into `m` (so a
  // scenario may perturb the plant's parameters). Throws SimError naming what is wrong.
  MotorPlant(mjModel* m, const RobotLayout& layout, const actuation::ActuationParameters& parameters);

  // Currents and commands to zero.
  void Reset();
  // Duty per motor (transmission order, Transmission::motor_parameters_index()), in the boards'
  // units; held until the next call. Throws SimError on a wrong size or a non-finite entry.
  void SetDuty(const Eigen::VectorXd& duty);

  // After mj_fwdPosition: the off-diagonal part of G^T I_m G into qM, then qLD and the
  // constraint projection again. Allocation-free.
  void AddCoupledRotorInertia(const mjModel* m, mjData* d) const;
  // Before mj_step2, with the state at t: shaft angles and speeds (eq. 5.8), the bridge voltage
  // from the duty, the current integrated exactly over the step (eq. 5.2), the shaft torques
  // k_t i (eq. 5.3) on the tendon motors. Allocation-free.
  void Actuate(mjData* d, const mjtNum* qpos, const mjtNum* qvel, double dt);

  const actuation::Transmission& transmission() const { return transmission_; }
  const std::vector<actuation::BrushlessMotorParameters>& motors() const { return motors_; }  // transmission order
  int num_motors() const { return transmission_.num_motors(); }
  const std::vector<std::string>& motor_names() const { return motor_names_; }

  // Of the last Actuate(), per motor [SI]: duty, bridge voltage, back-EMF voltage k_omega
  // dtheta_m, current at the start and mean over the step, shaft torque k_t i_mean, shaft angle and
  // speed at t.
  const Eigen::VectorXd& duty() const { return duty_; }
  const Eigen::VectorXd& voltage() const { return voltage_; }
  const Eigen::VectorXd& back_emf_voltage() const { return back_emf_; }
  const Eigen::VectorXd& current() const { return current_start_; }
  const Eigen::VectorXd& mean_current() const { return current_mean_; }
  const Eigen::VectorXd& shaft_torque() const { return shaft_torque_; }
  const Eigen::VectorXd& shaft_angle() const { return shaft_angle_; }
  const Eigen::VectorXd& shaft_speed() const { return shaft_speed_; }

 private:
  using Fail = std::function<void(const std::string&)>;  // throws SimError naming the scene
  int BindMotorTendon(mjModel* m, const RobotLayout& layout, int motor, const Fail& fail);
  void AddReflectedRotorInertia(mjModel* m, const RobotLayout& layout, const Fail& fail);
  struct OffDiagonal {
    int address;  // into qM
    double value;
  };
  actuation::Transmission transmission_;
  std::vector<actuation::BrushlessMotorParameters> motors_;
  std::vector<std::string> motor_names_;
  std::vector<int> actuator_;                // MuJoCo actuator per motor
  std::vector<int> joint_qpos_, joint_dof_;  // layout joints
  std::vector<OffDiagonal> off_diagonal_;
  Eigen::VectorXd duty_, voltage_, back_emf_, current_, current_start_, current_mean_, shaft_torque_;
  Eigen::VectorXd q_, dq_, shaft_angle_, shaft_speed_;
};

}  // namespace forcesim::sim
