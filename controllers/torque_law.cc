#include "controllers/torque_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace forcesim::controllers {

TorqueLaw::TorqueLaw(const ControlLawSetup& setup)
    : joints_(setup.joints), period_(setup.period), fallback_(setup, "torque") {
  const Eigen::Index n = static_cast<Eigen::Index>(joints_.size());
  auto gain = [&](const char* name) { return GainOf(setup, name, "torque"); };
  torque_ = gain("torque");
  gravity_compensation_ = gain("gravity_compensation");
  inertia_ = gain("inertia");
  damping_ = gain("damping");
  ki_ = gain("ki");
  integral_limit_ = gain("integral_limit");
  derivative_ = std::make_unique<BoardDerivative>(DerivativeSamples(gain("derivative_samples"), "torque"), period_);
  integral_ = Eigen::VectorXd::Zero(n);
  BindGain("torque", &torque_);
  BindGain("gravity_compensation", &gravity_compensation_);
  BindGain("inertia", &inertia_);
  BindGain("damping", &damping_);
  BindGain("ki", &ki_);
}

void TorqueLaw::Reset() {
  derivative_->Reset();
  integral_.setZero();
  fallback_.Reset();
}

void TorqueLaw::Update(const ControllerInput& input, ActuatorCommand& command) {
  const Eigen::VectorXd& q = input.sensors->joint_positions;
  const Eigen::VectorXd& dq = derivative_->Update(q, joints_);  // the boards' derivative
  for (size_t k = 0; k < joints_.size(); ++k) {
    const int j = joints_[k];
    const bool holding = fallback_.Hold(static_cast<int>(k), j, input, dq(k), command.joint_acceleration(j));
    command.desired_torque(j) = std::numeric_limits<double>::quiet_NaN();
    if (!holding) {
      const double tau_d = torque_(k) + gravity_compensation_(k) * input.gravity_torques(j);  // Sect. 6.3
      const double error = tau_d - input.virtual_joint_torques(j);
      // integrated only while ki > 0: a ki switched on during a run starts from zero
      if (ki_(k) > 0) integral_(k) = std::clamp(integral_(k) + error * period_, -integral_limit_(k), integral_limit_(k));
      // eq. 5.31 (5.34 with the integral)
      command.joint_acceleration(j) = (error - damping_(k) * dq(k) + ki_(k) * integral_(k)) / inertia_(k);
      command.desired_torque(j) = tau_d;
    }
    command.joint_fallback(j) = holding;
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
                {"integral_limit", "N m s", 1.0, 0, "clamp of the error integral", false},
                {"derivative_samples", "samples", 10, 1, "the boards' derivative: mean of the last N differences", false},
                {"gravity_compensation", "", 0, 0, "scale of the gravity compensator's tau_g added to the torque reference"}};
  for (const GainSpec& g : TorqueFallback::Gains()) info.gains.push_back(g);
  info.output = ActuatorCommand::Kind::kJointAcceleration;
  info.make = [](const ControlLawSetup& setup) { return std::make_unique<TorqueLaw>(setup); };
  return info;
}

FORCESIM_REGISTER_CONTROL_LAW(TorqueLaw::Info())

}  // namespace forcesim::controllers
