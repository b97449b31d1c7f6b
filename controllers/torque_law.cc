#include "controllers/torque_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace forcesim::controllers {

TorqueLaw::TorqueLaw(const ControlLawSetup& setup) : joints_(setup.joints), period_(setup.period) {
  const Eigen::Index n = static_cast<Eigen::Index>(joints_.size());
  auto gain = [&](const char* name) {
    const auto it = setup.gains.find(name);
    if (it == setup.gains.end() || it->second.size() != n)
      throw std::invalid_argument(std::string("torque: expected gain ") + name + " for each of " + std::to_string(n) + " joints");
    return it->second;
  };
  torque_ = gain("torque");
  inertia_ = gain("inertia");
  damping_ = gain("damping");
  ki_ = gain("ki");
  integral_limit_ = gain("integral_limit");
  watchdog_ = gain("watchdog");
  hold_kp_ = gain("hold_kp");
  hold_kd_ = gain("hold_kd");
  derivative_ = std::make_unique<BoardDerivative>(DerivativeSamples(gain("derivative_samples"), "torque"), period_);
  q_ = q_hold_ = integral_ = Eigen::VectorXd::Zero(n);
  holding_.assign(n, false);
}

void TorqueLaw::Reset() {
  derivative_->Reset();
  integral_.setZero();
  holding_.assign(holding_.size(), false);
}

void TorqueLaw::Update(const ControllerInput& input, ActuatorCommand& command) {
  const Eigen::VectorXd& q = input.sensors->joint_positions;
  for (size_t k = 0; k < joints_.size(); ++k) q_(k) = q(joints_[k]);
  const Eigen::VectorXd& dq = derivative_->Update(q_);  // the boards' derivative
  for (size_t k = 0; k < joints_.size(); ++k) {
    const int j = joints_[k];
    const double tau_hat = input.virtual_joint_torques(j);
    if (!std::isfinite(tau_hat) || input.time - input.virtual_torques_time > watchdog_(k)) {
      if (!holding_[k]) q_hold_(k) = q(j);
      holding_[k] = true;
      command.joint_acceleration(j) = hold_kp_(k) * (q_hold_(k) - q(j)) - hold_kd_(k) * dq(k);
    } else {
      holding_[k] = false;
      const double error = torque_(k) - tau_hat;
      integral_(k) = std::clamp(integral_(k) + error * period_, -integral_limit_(k), integral_limit_(k));
      // eq. 5.31 (5.34 with the integral)
      command.joint_acceleration(j) = (error - damping_(k) * dq(k) + ki_(k) * integral_(k)) / inertia_(k);
    }
    command.joint_fallback(j) = holding_[k];
  }
}

ControlLawInfo TorqueLaw::Info() {
  ControlLawInfo info;
  info.name = "torque";
  info.description = "torque control on the virtual joint torques through the decoupled motor input (thesis eq. 5.31, 5.34)";
  info.gains = {{"torque", "N m", 0, -1e9, "desired joint torque tau_d"},
                {"inertia", "kg m^2", 0.2, 1e-6, "desired inertia I_d"},
                {"damping", "N m s/rad", 1.0, 0, "desired damping D_d"},
                {"ki", "1/s", 0, 0, "integral of the torque error (eq. 5.34)"},
                {"integral_limit", "N m s", 1.0, 0, "clamp of the error integral"},
                {"watchdog", "s", 0.2, 0, "virtual torques older than this: hold position (the boards' 200 ms)"},
                {"hold_kp", "1/s^2", 100, 0, "the fallback's position gain"},
                {"hold_kd", "1/s", 20, 0, "the fallback's damping"},
                {"derivative_samples", "samples", 10, 1, "the boards' derivative: mean of the last N differences"}};
  info.make = [](const ControlLawSetup& setup) { return std::make_unique<TorqueLaw>(setup); };
  return info;
}

FORCESIM_REGISTER_CONTROL_LAW(TorqueLaw::Info())

}  // namespace forcesim::controllers
