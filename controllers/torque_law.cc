#include "controllers/torque_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace forcesim::controllers {

TorqueLaw::TorqueLaw(const ControlLawSetup& setup) : joints_(setup.joints), loop_(setup, "torque") {
  torque_ = GainOf(setup, "torque", "torque");
  damping_ = GainOf(setup, "damping", "torque");
  BindGain("torque", &torque_);
  BindGain("damping", &damping_);
  BindGain("inertia", &loop_.inertia);
  BindGain("gravity_compensation", &loop_.gravity_compensation);
  BindGain("ki", &loop_.ki);
}

void TorqueLaw::Reset() { loop_.Reset(); }

void TorqueLaw::Update(const ControllerInput& input, ActuatorCommand& command) {
  loop_.UpdateVelocities(input);  // the boards' derivative
  // eq. 5.31 (5.34 with ki): tau_d plus tau_g (Sect. 6.3), D_d on the joint's speed
  for (size_t k = 0; k < joints_.size(); ++k) loop_.Apply(static_cast<int>(k), input, torque_(k), damping_(k), command);
}

ControlLawInfo TorqueLaw::Info() {
  ControlLawInfo info;
  info.name = "torque";
  info.description =
      "torque control on the virtual joint torques through the decoupled motor input (thesis eq. 5.31, 5.34)";
  info.gains = {{"torque", "N m", 0, -1e9, "desired joint torque tau_d"},
                {"damping", "N m s/rad", 1.0, 0, "desired damping D_d"}};
  for (const GainSpec& g : TorqueLoop::Gains()) info.gains.push_back(g);
  info.output = ActuatorCommand::Kind::kJointAcceleration;
  info.make = [](const ControlLawSetup& setup) { return std::make_unique<TorqueLaw>(setup); };
  return info;
}

FORCESIM_REGISTER_CONTROL_LAW(TorqueLaw::Info())

}  // namespace forcesim::controllers
