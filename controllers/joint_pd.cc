#include "controllers/joint_pd.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace forcesim::controllers {

JointPdLaw::JointPdLaw(const ControlLawSetup& setup) : joints_(setup.joints), period_(setup.period) {
  const Eigen::Index n = static_cast<Eigen::Index>(joints_.size());
  auto gain = [&](const char* name) { return GainOf(setup, name, "joint_pd"); };
  if (!(period_ > 0)) throw std::invalid_argument("joint_pd: expected a positive period");
  kp_ = gain("kp");
  kd_ = gain("kd");
  ki_ = gain("ki");
  integral_limit_ = gain("integral_limit");
  BindGain("kp", &kp_);
  BindGain("kd", &kd_);
  BindGain("ki", &ki_);
  const Eigen::VectorXd cutoff = gain("velocity_filter_cutoff");
  // Discrete first-order low-pass: alpha = dt / (dt + 1 / (2 pi fc)).
  filter_alpha_.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double tau = 1.0 / (2 * M_PI * cutoff(k));
    filter_alpha_(k) = period_ / (period_ + tau);
  }
  q_previous_ = dq_hat_ = integral_ = Eigen::VectorXd::Zero(n);
}

void JointPdLaw::Reset() {
  has_previous_ = false;
  dq_hat_.setZero();
  integral_.setZero();
}

void JointPdLaw::Update(const ControllerInput& input, ActuatorCommand& command) {
  const Eigen::VectorXd& q = input.sensors->joint_positions;
  for (size_t k = 0; k < joints_.size(); ++k) {
    const int j = joints_[k];
    if (has_previous_) dq_hat_(k) += filter_alpha_(k) * ((q(j) - q_previous_(k)) / period_ - dq_hat_(k));
    q_previous_(k) = q(j);
    const double e = input.joint_position_reference(j) - q(j);
    // the integral of ki e (a ki changed at run time does not rescale what was integrated)
    integral_(k) = std::clamp(integral_(k) + ki_(k) * e * period_, -integral_limit_(k), integral_limit_(k));
    command.joint_torque(j) = kp_(k) * e + kd_(k) * (input.joint_velocity_reference(j) - dq_hat_(k)) + integral_(k);
    command.desired_torque(j) = command.joint_torque(j);
  }
  has_previous_ = true;
}

ControlLawInfo JointPdLaw::Info() {
  ControlLawInfo info;
  info.name = "joint_pd";
  info.description =
      "joint PID on the encoders, joint torques out: tau = kp (q_ref - q) + kd (dq_ref - dq_hat) + integral of ki "
      "(q_ref - q)";
  info.gains = {
      {"kp", "N m/rad", 60, 0, "stiffness"},
      {"kd", "N m s/rad", 2, 0, "damping on the filtered encoder velocity"},
      {"ki", "N m/(rad s)", 0, 0, "integral gain"},
      {"integral_limit", "N m", 1000, 0, "bound of the integral term", false},
      {"velocity_filter_cutoff", "Hz", 50, 1e-6, "cut-off of the first-order filter on the encoder velocity", false}};
  info.output = ActuatorCommand::Kind::kJointTorque;
  info.make = [](const ControlLawSetup& setup) { return std::make_unique<JointPdLaw>(setup); };
  return info;
}

FORCESIM_REGISTER_CONTROL_LAW(JointPdLaw::Info())

}  // namespace forcesim::controllers
