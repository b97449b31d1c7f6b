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

#include "controllers/control_law.h"
#include "controllers/torque_loop.h"

namespace forcesim::controllers {

class TorqueLaw : public ControlLaw {
 public:
  // Gains per joint: torque [N m] (tau_d), damping [N m s/rad], and the torque loop's
  // (TorqueLoop::Gains(): inertia, ki, integral_limit, derivative_samples, gravity_compensation,
  // the fallback's).
  explicit TorqueLaw(const ControlLawSetup& setup);

  void Reset() override;
  void Update(const ControllerInput& input, ActuatorCommand& command) override;

  static ControlLawInfo Info();

 private:
  std::vector<int> joints_;
  Eigen::VectorXd torque_, damping_;
  TorqueLoop loop_;  // eq. 5.31/5.34, with inertia, ki, tau_g scale
};

}  // namespace forcesim::controllers
