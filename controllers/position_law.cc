#include "controllers/position_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace forcesim::controllers {

PositionLaw::PositionLaw(const ControlLawSetup& setup) : joints_(setup.joints), period_(setup.period) {
  const Eigen::Index n = static_cast<Eigen::Index>(joints_.size());
  auto gain = [&](const char* name) { return GainOf(setup, name, "position"); };
  kp_ = gain("kp");
  kd_ = gain("kd");
  ki_ = gain("ki");
  integral_limit_ = gain("integral_limit");
  derivative_ =
      std::make_unique<board::BoardDerivative>(DerivativeSamples(gain("derivative_samples"), "position"), period_);
  integral_ = Eigen::VectorXd::Zero(n);
  BindGain("kp", &kp_);
  BindGain("kd", &kd_);
  BindGain("ki", &ki_);
}

void PositionLaw::Reset() {
  derivative_->Reset();
  integral_.setZero();
}

void PositionLaw::Update(const ControllerInput& input, ActuatorCommand& command) {
  const Eigen::VectorXd& q = input.sensors->joint_positions;
  const Eigen::VectorXd& dq_hat = derivative_->Update(q, joints_);  // the boards' derivative
  for (size_t k = 0; k < joints_.size(); ++k) {
    const int j = joints_[k];
    const double dq = dq_hat(k);
    const double e = input.joint_position_reference(j) - q(j);
    // integrated only while ki > 0: a ki switched on during a run starts from zero
    if (ki_(k) > 0) integral_(k) = std::clamp(integral_(k) + e * period_, -integral_limit_(k), integral_limit_(k));
    // eq. 5.26 (5.29 with the integral)
    command.joint_acceleration(j) = input.joint_acceleration_reference(j) +
                                    kd_(k) * (input.joint_velocity_reference(j) - dq) + kp_(k) * e +
                                    ki_(k) * integral_(k);
  }
}

ControlLawInfo PositionLaw::Info() {
  ControlLawInfo info;
  info.name = "position";
  info.description =
      "position control through the decoupled motor input (thesis eq. 5.26, 5.29): y = q_d'' + kd e' + kp e + ki int e";
  info.gains = {
      {"kp", "1/s^2", 100, 0, "stiffness of the error dynamics e'' + kd e' + kp e = 0"},
      {"kd", "1/s", 20, 0, "damping of the error dynamics"},
      {"ki", "1/s^3", 0, 0, "integral of the position error (eq. 5.29)"},
      {"integral_limit", "rad s", 0.1, 0, "clamp of the error integral", false},
      {"derivative_samples", "samples", 10, 1, "the boards' derivative: mean of the last N differences", false}};
  info.output = ActuatorCommand::Kind::kJointAcceleration;
  info.make = [](const ControlLawSetup& setup) { return std::make_unique<PositionLaw>(setup); };
  return info;
}

FORCESIM_REGISTER_CONTROL_LAW(PositionLaw::Info())

}  // namespace forcesim::controllers
