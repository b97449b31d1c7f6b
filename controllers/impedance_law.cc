#include "controllers/impedance_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace forcesim::controllers {

ImpedanceLaw::ImpedanceLaw(const ControlLawSetup& setup) : joints_(setup.joints), loop_(setup, "impedance") {
  damping_ = GainOf(setup, "damping", "impedance");
  stiffness_ = GainOf(setup, "stiffness", "impedance");
  torque_offset_ = GainOf(setup, "torque_offset", "impedance");
  BindGain("damping", &damping_);
  BindGain("stiffness", &stiffness_);
  BindGain("torque_offset", &torque_offset_);
  BindGain("inertia", &loop_.inertia);
  BindGain("gravity_compensation", &loop_.gravity_compensation);
  BindGain("ki", &loop_.ki);
}

void ImpedanceLaw::Reset() { loop_.Reset(); }

void ImpedanceLaw::Update(const ControllerInput& input, ActuatorCommand& command) {
  const Eigen::VectorXd& q = input.sensors->joint_positions;
  const Eigen::VectorXd& dq = loop_.UpdateVelocities(input);  // the boards' derivative
  for (size_t k = 0; k < joints_.size(); ++k) {
    const int j = joints_[k];
    // eq. 5.37 (the loop adds tau_g to tau_hat_d, Sect. 6.3), its damping inside tau_d
    const double tau_d = loop_.inertia(k) * input.joint_acceleration_reference(j) +
                         damping_(k) * (input.joint_velocity_reference(j) - dq(k)) +
                         stiffness_(k) * (input.joint_position_reference(j) - q(j)) + torque_offset_(k);
    loop_.Apply(static_cast<int>(k), input, tau_d, 0.0, command);
  }
}

ControlLawInfo ImpedanceLaw::Info() {
  ControlLawInfo info;
  info.name = "impedance";
  info.description = "impedance on the virtual joint torques through the decoupled motor input (thesis eq. 5.37)";
  info.gains = {{"damping", "N m s/rad", 1.0, 0, "desired damping D_d"},
                {"stiffness", "N m/rad", 5.0, 0, "desired stiffness K_d"},
                {"torque_offset", "N m", 0, -1e9, "torque offset tau_hat_d (e.g. gravity)"}};
  for (const GainSpec& g : TorqueLoop::Gains()) info.gains.push_back(g);
  info.output = ActuatorCommand::Kind::kJointAcceleration;
  info.make = [](const ControlLawSetup& setup) { return std::make_unique<ImpedanceLaw>(setup); };
  return info;
}

FORCESIM_REGISTER_CONTROL_LAW(ImpedanceLaw::Info())

}  // namespace forcesim::controllers
