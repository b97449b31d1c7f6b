#include "controllers/torque_fallback.h"

#include <cmath>

namespace forcesim::controllers {

TorqueFallback::TorqueFallback(const ControlLawSetup& setup, const std::string& law)
    : watchdog_(GainOf(setup, "watchdog", law)),
      hold_kp_(GainOf(setup, "hold_kp", law)),
      hold_kd_(GainOf(setup, "hold_kd", law)),
      q_hold_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(setup.joints.size()))),
      holding_(setup.joints.size(), false) {}

bool TorqueFallback::Hold(int k, int j, const ControllerInput& input, double dq, double& acceleration) {
  const double tau_hat = input.virtual_joint_torques(j);
  const double q = input.sensors->joint_positions(j);
  if (std::isfinite(tau_hat) && input.time - input.virtual_torques_time <= watchdog_(k)) {
    holding_[k] = false;
    return false;
  }
  if (!holding_[k]) q_hold_(k) = q;  // hold where the torques went away
  holding_[k] = true;
  acceleration = hold_kp_(k) * (q_hold_(k) - q) - hold_kd_(k) * dq;
  return true;
}

std::vector<GainSpec> TorqueFallback::Gains() {
  return {{"watchdog", "s", 0.2, 0, "virtual torques older than this: hold position (the boards' 200 ms)", false},
          {"hold_kp", "1/s^2", 100, 0, "the fallback's position gain", false},
          {"hold_kd", "1/s", 20, 0, "the fallback's damping", false}};
}

}  // namespace forcesim::controllers
