#include "controllers/torque_loop.h"

#include <algorithm>
#include <limits>

namespace forcesim::controllers {

TorqueLoop::TorqueLoop(const ControlLawSetup& setup, const std::string& law)
    : joints_(setup.joints), period_(setup.period), fallback_(setup, law) {
  inertia = GainOf(setup, "inertia", law);
  ki = GainOf(setup, "ki", law);
  gravity_compensation = GainOf(setup, "gravity_compensation", law);
  integral_limit_ = GainOf(setup, "integral_limit", law);
  integral_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints_.size()));
  derivative_ = std::make_unique<board::BoardDerivative>(
      DerivativeSamples(GainOf(setup, "derivative_samples", law), law), period_);
}

std::vector<GainSpec> TorqueLoop::Gains() {
  std::vector<GainSpec> gains = {
      {"inertia", "kg m^2", 0.2, 1e-6, "desired inertia I_d"},
      {"ki", "1/s", 0, 0, "integral of the torque error (eq. 5.34, 5.38)"},
      {"integral_limit", "N m s", 1.0, 0, "clamp of the torque error's integral", false},
      {"derivative_samples", "samples", 10, 1, "the boards' derivative: mean of the last N differences", false},
      {"gravity_compensation", "", 0, 0, "scale of the gravity compensator's tau_g added to the torque reference"}};
  for (const GainSpec& g : TorqueFallback::Gains()) gains.push_back(g);
  return gains;
}

void TorqueLoop::Reset() {
  derivative_->Reset();
  fallback_.Reset();
  integral_.setZero();
}

const Eigen::VectorXd& TorqueLoop::UpdateVelocities(const ControllerInput& input) {
  velocities_ = &derivative_->Update(input.sensors->joint_positions, joints_);
  return *velocities_;
}

void TorqueLoop::Apply(int k, const ControllerInput& input, double tau_d, double velocity_damping,
                       ActuatorCommand& command) {
  const int j = joints_[k];
  const double dq = (*velocities_)(k);
  const bool holding = fallback_.Hold(k, j, input, dq, command.joint_acceleration(j));
  command.joint_fallback(j) = holding;
  command.desired_torque(j) = std::numeric_limits<double>::quiet_NaN();
  if (holding) return;
  tau_d += gravity_compensation(k) * input.gravity_torques(j);  // tau_hat_d = tau_g (Sect. 6.3)
  const double error = tau_d - input.virtual_joint_torques(j);
  if (ki(k) > 0) integral_(k) = std::clamp(integral_(k) + error * period_, -integral_limit_(k), integral_limit_(k));
  command.joint_acceleration(j) = (error - velocity_damping * dq + ki(k) * integral_(k)) / inertia(k);
  command.desired_torque(j) = tau_d;
}

}  // namespace forcesim::controllers
