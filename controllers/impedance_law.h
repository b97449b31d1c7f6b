// Impedance control on the estimator's virtual joint torques through the decoupled motor input
// (thesis Sect. 5.2.3, eq. 5.37, the form the robot ran), registered as `impedance`:
//   tau_d = I_d q_d'' + D_d (q_d' - q') + K_d (q_d - q) + tau_offset,   y = (tau_d - tau_hat) / I_d,
// with tau_hat the virtual joint torque of eq. 4.1, held between the estimator's updates. At rest
// the joint settles where K_d (q_d - q) + tau_offset = tau_hat, so an external torque tau_ext
// deflects it by tau_ext / K_d (eq. 5.36) and a tau_offset equal to gravity's torque removes the
// gravity error (Sect. 6.3).
//
// theta'' = y holds under a load only with the decoupling's load term (T_tau tau_j, eq. 5.44, fed
// the same virtual torques): without it a static load deflects the joint by (1 + I_d / (I_r + I_j))
// times tau_ext / K_d instead (Sect. 5.2.5 reports that the real robot ran without the term).
//
// The integral variant (Sect. 5.2.4, eq. 5.38/5.39): the torque error is also integrated,
//   y = (tau_d - tau_hat + ki int (tau_d - tau_hat)) / I_d   (K_p = 1 / I_d, K_i = ki / I_d),
// the integral clamped to +-integral_limit as on the boards. At rest the integral stops only where
// tau_d = tau_hat, so the stiffness law K_d e = tau_ext holds whatever the plant does with y (a
// neglected load term, wrong motor constants). The printed eq. 5.38 also subtracts K_i K_p theta_d;
// the text defines that term nowhere else, and it is left out.
//
// Fallback: when the virtual torque of a joint is not a number (the estimator cannot observe it,
// e.g. between two contacts) or older than `watchdog` seconds (the boards' 200 ms), the joint holds
// the position it had at that moment with a PD on y (hold_kp, hold_kd) until torques return; the
// command reports it (ActuatorCommand::joint_fallback).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "controllers/control_law.h"
#include "controllers/torque_loop.h"

namespace forcesim::controllers {

class ImpedanceLaw : public ControlLaw {
 public:
  // Gains per joint: damping [N m s/rad], stiffness [N m/rad], torque_offset [N m], and the torque
  // loop's (TorqueLoop::Gains(): inertia, ki, integral_limit, derivative_samples,
  // gravity_compensation, the fallback's).
  explicit ImpedanceLaw(const ControlLawSetup& setup);

  void Reset() override;
  void Update(const ControllerInput& input, ActuatorCommand& command) override;

  static ControlLawInfo Info();

 private:
  std::vector<int> joints_;
  Eigen::VectorXd damping_, stiffness_, torque_offset_;
  TorqueLoop loop_;  // the torque loop tau_d feeds (eq. 5.37/5.38), with inertia, ki, tau_g scale
};

}  // namespace forcesim::controllers
