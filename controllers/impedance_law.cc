#include "controllers/impedance_law.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace forcesim::controllers {

ImpedanceLaw::ImpedanceLaw(const ControlLawSetup& setup) : joints_(setup.joints) {
  const Eigen::Index n = static_cast<Eigen::Index>(joints_.size());
  auto gain = [&](const char* name) {
    const auto it = setup.gains.find(name);
    if (it == setup.gains.end() || it->second.size() != n)
      throw std::invalid_argument(std::string("impedance: expected gain ") + name + " for each of " + std::to_string(n) + " joints");
    return it->second;
  };
  inertia_ = gain("inertia");
  damping_ = gain("damping");
  stiffness_ = gain("stiffness");
  torque_offset_ = gain("torque_offset");
  watchdog_ = gain("watchdog");
  hold_kp_ = gain("hold_kp");
  hold_kd_ = gain("hold_kd");
  derivative_ = std::make_unique<BoardDerivative>(DerivativeSamples(gain("derivative_samples"), "impedance"), setup.period);
  q_ = q_hold_ = Eigen::VectorXd::Zero(n);
  holding_.assign(n, false);
}

void ImpedanceLaw::Reset() {
  derivative_->Reset();
  holding_.assign(holding_.size(), false);
}

void ImpedanceLaw::Update(const ControllerInput& input, ActuatorCommand& command) {
  const Eigen::VectorXd& q = input.sensors->joint_positions;
  for (size_t k = 0; k < joints_.size(); ++k) q_(k) = q(joints_[k]);
  const Eigen::VectorXd& dq = derivative_->Update(q_);  // the boards' derivative
  for (size_t k = 0; k < joints_.size(); ++k) {
    const int j = joints_[k];
    const double tau_hat = input.virtual_joint_torques(j);
    const bool unusable = !std::isfinite(tau_hat) || input.time - input.virtual_torques_time > watchdog_(k);
    if (unusable) {
      // fall back to holding the position of the moment the torques went away
      if (!holding_[k]) q_hold_(k) = q(j);
      holding_[k] = true;
      command.joint_acceleration(j) = hold_kp_(k) * (q_hold_(k) - q(j)) - hold_kd_(k) * dq(k);
    } else {
      holding_[k] = false;
      // eq. 5.37
      const double tau_d = inertia_(k) * input.joint_acceleration_reference(j) +
                           damping_(k) * (input.joint_velocity_reference(j) - dq(k)) +
                           stiffness_(k) * (input.joint_position_reference(j) - q(j)) + torque_offset_(k);
      command.joint_acceleration(j) = (tau_d - tau_hat) / inertia_(k);
    }
    command.joint_fallback(j) = holding_[k];
  }
}

ControlLawInfo ImpedanceLaw::Info() {
  ControlLawInfo info;
  info.name = "impedance";
  info.description = "impedance on the virtual joint torques through the decoupled motor input (thesis eq. 5.37)";
  info.gains = {{"inertia", "kg m^2", 0.2, 1e-6, "desired inertia I_d"},
                {"damping", "N m s/rad", 1.0, 0, "desired damping D_d"},
                {"stiffness", "N m/rad", 5.0, 0, "desired stiffness K_d"},
                {"torque_offset", "N m", 0, -1e9, "torque offset tau_hat_d (e.g. gravity)"},
                {"watchdog", "s", 0.2, 0, "virtual torques older than this: hold position (the boards' 200 ms)"},
                {"hold_kp", "1/s^2", 100, 0, "the fallback's position gain"},
                {"hold_kd", "1/s", 20, 0, "the fallback's damping"},
                {"derivative_samples", "samples", 10, 1, "the boards' derivative: mean of the last N differences"}};
  info.make = [](const ControlLawSetup& setup) { return std::make_unique<ImpedanceLaw>(setup); };
  return info;
}

FORCESIM_REGISTER_CONTROL_LAW(ImpedanceLaw::Info())

}  // namespace forcesim::controllers
