// The boards' torque loop on the estimator's virtual joint torques, which the torque and the
// impedance laws share (thesis Sect. 5.2.3: eq. 5.37 "reuses part of the code which performs torque
// control"). Per joint k, given the law's torque reference tau_d:
//   e = tau_d - tau_hat,   I = clamp(I + e dt, +-integral_limit)  (only while ki > 0, so a ki
//   switched on during a run starts from zero),
//   y = (e - D_v q' + ki I) / I_d                                (eq. 5.33/5.34; 5.37/5.38 with D_v = 0)
// with q' the boards' derivative of the encoders. When tau_hat is missing or stale the joint holds
// its position instead (torque_fallback.h). Writes y, the desired torque (NaN while holding) and the
// fallback flag into the command.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "controllers/board/board_derivative.h"
#include "controllers/control_law.h"
#include "controllers/torque_fallback.h"

namespace forcesim::controllers {

class TorqueLoop {
 public:
  // Reads the gains of Gains() from `setup`; `law` names the law in errors.
  TorqueLoop(const ControlLawSetup& setup, const std::string& law);
  // inertia [kg m^2], ki [1/s], integral_limit [N m s], derivative_samples, gravity_compensation,
  // and the fallback's watchdog [s], hold_kp [1/s^2], hold_kd [1/s].
  static std::vector<GainSpec> Gains();

  void Reset();
  // The boards' derivative of the law's joints, once per update before Apply().
  const Eigen::VectorXd& UpdateVelocities(const ControllerInput& input);
  // The law's k-th joint: tau_d [N m] (without tau_g: the loop adds gravity_compensation x tau_g),
  // D_v [N m s/rad] on the derivative of UpdateVelocities().
  void Apply(int k, const ControllerInput& input, double tau_d, double velocity_damping, ActuatorCommand& command);

  // Gains a law may change during a run (bind them with ControlLaw::BindGain).
  Eigen::VectorXd inertia, ki, gravity_compensation;

 private:
  std::vector<int> joints_;
  double period_;
  Eigen::VectorXd integral_limit_, integral_;
  std::unique_ptr<board::BoardDerivative> derivative_;
  TorqueFallback fallback_;
  const Eigen::VectorXd* velocities_ = nullptr;
};

}  // namespace forcesim::controllers
