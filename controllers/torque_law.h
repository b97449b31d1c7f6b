// Torque control on the estimator's virtual joint torques through the decoupled motor input
// (thesis Sect. 5.2.2), registered as `torque`:
//   y = [ tau_d - tau_hat - D_d q' + K_i integral (tau_d - tau_hat) ] / I_d   (eq. 5.31; 5.34 with K_i)
// so that with theta'' = y the joint obeys I_d q'' + D_d q' = tau_d - tau_hat (eq. 5.32): a free joint
// with no load (tau_hat = 0 at constant speed) settles at the velocity (tau_d - tau_hat) / D_d. The
// integral is taken of the same error as the proportional term (the thesis prints eq. 5.34 with
// the opposite sign, which would be unstable) and clamped. Needs the decoupling's load term, as
// `impedance`; the same NaN / 200 ms-watchdog fallback to holding position.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "controllers/board_derivative.h"
#include "controllers/control_law.h"
#include "controllers/torque_fallback.h"

namespace forcesim::controllers {

class TorqueLaw : public ControlLaw {
 public:
  // Gains per joint: torque [N m] (tau_d), inertia [kg m^2], damping [N m s/rad], ki [1/s],
  // integral_limit [N m s], watchdog [s], hold_kp [1/s^2], hold_kd [1/s], derivative_samples.
  explicit TorqueLaw(const ControlLawSetup& setup);

  void Reset() override;
  void Update(const ControllerInput& input, ActuatorCommand& command) override;

  static ControlLawInfo Info();

 private:
  std::vector<int> joints_;
  double period_;
  Eigen::VectorXd torque_, inertia_, damping_, ki_, integral_limit_, gravity_compensation_;
  std::unique_ptr<BoardDerivative> derivative_;
  TorqueFallback fallback_;
  Eigen::VectorXd integral_;
};

}  // namespace forcesim::controllers
