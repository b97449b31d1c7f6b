#include "controllers/impedance_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace forcesim::controllers {

ImpedanceLaw::ImpedanceLaw(const ControlLawSetup& setup)
    : joints_(setup.joints), period_(setup.period), fallback_(setup, "impedance") {
  auto gain = [&](const char* name) { return GainOf(setup, name, "impedance"); };
  inertia_ = gain("inertia");
  damping_ = gain("damping");
  stiffness_ = gain("stiffness");
  torque_offset_ = gain("torque_offset");
  gravity_compensation_ = gain("gravity_compensation");
  ki_ = gain("ki");
  integral_limit_ = gain("integral_limit");
  integral_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints_.size()));
  BindGain("inertia", &inertia_);
  BindGain("damping", &damping_);
  BindGain("stiffness", &stiffness_);
  BindGain("torque_offset", &torque_offset_);
  BindGain("gravity_compensation", &gravity_compensation_);
  BindGain("ki", &ki_);
  derivative_ = std::make_unique<BoardDerivative>(DerivativeSamples(gain("derivative_samples"), "impedance"), setup.period);
}

void ImpedanceLaw::Reset() {
  derivative_->Reset();
  fallback_.Reset();
  integral_.setZero();
}

void ImpedanceLaw::Update(const ControllerInput& input, ActuatorCommand& command) {
  const Eigen::VectorXd& q = input.sensors->joint_positions;
  const Eigen::VectorXd& dq = derivative_->Update(q, joints_);  // the boards' derivative
  for (size_t k = 0; k < joints_.size(); ++k) {
    const int j = joints_[k];
    const bool holding = fallback_.Hold(static_cast<int>(k), j, input, dq(k), command.joint_acceleration(j));
    command.desired_torque(j) = std::numeric_limits<double>::quiet_NaN();
    if (!holding) {
      // eq. 5.37
      const double tau_d = inertia_(k) * input.joint_acceleration_reference(j) +
                           damping_(k) * (input.joint_velocity_reference(j) - dq(k)) +
                           stiffness_(k) * (input.joint_position_reference(j) - q(j)) + torque_offset_(k) +
                           gravity_compensation_(k) * input.gravity_torques(j);  // tau_hat_d = tau_g (Sect. 6.3)
      const double error = tau_d - input.virtual_joint_torques(j);
      // integrated only while ki > 0: a ki switched on during a run starts from zero
      if (ki_(k) > 0) integral_(k) = std::clamp(integral_(k) + error * period_, -integral_limit_(k), integral_limit_(k));
      command.joint_acceleration(j) = (error + ki_(k) * integral_(k)) / inertia_(k);  // eq. 5.37 (5.38 with ki)
      command.desired_torque(j) = tau_d;
    }
    command.joint_fallback(j) = holding;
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
                {"derivative_samples", "samples", 10, 1, "the boards' derivative: mean of the last N differences", false},
                {"gravity_compensation", "", 0, 0, "scale of the gravity compensator's tau_g added to the torque reference"},
                {"ki", "1/s", 0, 0, "integral of the torque error (eq. 5.38)"},
                {"integral_limit", "N m s", 1.0, 0, "clamp of the torque error's integral", false}};
  for (const GainSpec& g : TorqueFallback::Gains()) info.gains.push_back(g);
  info.output = ActuatorCommand::Kind::kJointAcceleration;
  info.make = [](const ControlLawSetup& setup) { return std::make_unique<ImpedanceLaw>(setup); };
  return info;
}

FORCESIM_REGISTER_CONTROL_LAW(ImpedanceLaw::Info())

}  // namespace forcesim::controllers
