// The controller interface. A control law drives one set of joints (a joint group of the robot
// configuration, or several) from what the robot's software has — the sensor frame, the
// estimator's virtual joint torques, the references and its own nominal parameters — never the
// simulator's truth or MuJoCo. It runs at its own period; between its updates the session holds
// its last command (zero-order hold, as the motor boards hold the last value they received).
//
// Adding a law: one file in controllers/ that defines a ControlLaw and registers it with
// FORCESIM_REGISTER_CONTROL_LAW; scenarios then name it (`law: <name>`) with its gains.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/sensor_frame.h"

namespace forcesim::controllers {

// What every law sees at one of its ticks. Joint vectors are in the robot's joint order (the
// order of SensorFrame::joint_positions).
struct ControllerInput {
  double time = 0;  // [s], the instant the command will act from
  // The latest sensor frame (of the previous 1 ms tick; before the first tick every field is
  // zero except joint_positions, which hold the commanded start posture).
  const sensors::SensorFrame* sensors = nullptr;
  // The estimator's latest virtual joint torques (thesis eq. 4.1) [N m], held between its
  // updates; NaN where the estimator cannot observe a joint (between two contacts) or has not
  // run yet.
  Eigen::VectorXd virtual_joint_torques;
  double virtual_torques_time = -std::numeric_limits<double>::infinity();  // [s] when computed
  // The gravity compensator's torques tau_g (thesis eq. 6.5) [N m], held between its updates;
  // zero when the scenario runs none.
  Eigen::VectorXd gravity_torques;
  Eigen::VectorXd joint_position_reference;      // [rad]
  Eigen::VectorXd joint_velocity_reference;      // [rad/s]
  Eigen::VectorXd joint_acceleration_reference;  // [rad/s^2]
};

// What the actuators receive. A law writes only its own joints' (or motors') entries.
struct ActuatorCommand {
  enum class Kind { kJointTorque, kJointAcceleration, kMotorDuty };
  Eigen::VectorXd joint_torque;  // [N m] per joint: ideal joint-torque actuation, or through the
                                 // motors' nominal static model (joint_torque_to_duty.h)
  // y [rad/s^2] per joint: the decoupled input of thesis eq. 5.24, turned into duty by the
  // decoupling of eq. 5.25 (motor_decoupling.h); needs the motors
  Eigen::VectorXd joint_acceleration;
  Eigen::VectorXd motor_duty;  // PWM duty per motor in the boards' units: motor-side actuation
  // Per joint, 1 while its law has fallen back (e.g. to holding position without torques).
  Eigen::VectorXi joint_fallback;
  // Per joint, the torque tau_d [N m] its law wants the joint to transmit (the torque and
  // impedance laws' reference, the PD's joint torque); NaN where a law tracks no torque
  // (position control, a fallback) or no law drives the joint. For the outputs only.
  Eigen::VectorXd desired_torque;

  // Every entry sized: zero commands, no fallback, NaN desired torques.
  static ActuatorCommand Idle(int num_joints, int num_motors) {
    ActuatorCommand c;
    c.joint_torque = c.joint_acceleration = Eigen::VectorXd::Zero(num_joints);
    c.motor_duty = Eigen::VectorXd::Zero(num_motors);
    c.joint_fallback = Eigen::VectorXi::Zero(num_joints);
    c.desired_torque = Eigen::VectorXd::Constant(num_joints, std::numeric_limits<double>::quiet_NaN());
    return c;
  }
};

// A gain a law takes, with its default: a scenario may give it for all the law's joints and
// override it per joint name prefix.
struct GainSpec {
  std::string name;  // e.g. "kp"
  std::string unit;  // e.g. "N m/rad"
  double default_value = 0;
  double minimum = 0;   // smallest accepted value
  std::string meaning;  // one line for --help and errors
  bool runtime = true;  // a scenario may change it during a run (controllers[i].schedule)
};

// How a law instance is set up: its joints, its period and one value of each gain per joint.
struct ControlLawSetup {
  std::vector<int> joints;                       // indices in the robot's joint order
  std::vector<std::string> joint_names;          // the same joints' names
  double period = 1e-3;                          // [s], a multiple of the simulation step
  std::map<std::string, Eigen::VectorXd> gains;  // GainSpec::name -> one value per entry of joints
};

class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  // Forgets any history (filters, integrals); the next Update() starts afresh.
  virtual void Reset() = 0;
  // Writes the command entries of its joints from `input` (the part ControlLawInfo::output
  // names). Called once per period; must not allocate.
  virtual void Update(const ControllerInput& input, ActuatorCommand& command) = 0;

  // Changes a gain during a run, one value per joint of the law (as iCub's high-level commands
  // changed stiffness and damping, thesis Sect. 5.2.5); takes effect at the next Update(). Throws
  // std::invalid_argument for a gain the law cannot change at run time or a wrong size. Does not
  // allocate.
  void SetGain(const std::string& name, const Eigen::VectorXd& values);

 protected:
  // Makes the law's gain `name` changeable by SetGain: the law keeps its values in *values.
  void BindGain(const std::string& name, Eigen::VectorXd* values) { bound_gains_.emplace_back(name, values); }

 private:
  std::vector<std::pair<std::string, Eigen::VectorXd*>> bound_gains_;
};

struct ControlLawInfo {
  std::string name;         // what scenarios write after `law:`
  std::string description;  // one line
  std::vector<GainSpec> gains;
  ActuatorCommand::Kind output = ActuatorCommand::Kind::kJointTorque;  // the part of the command it writes
  std::function<std::unique_ptr<ControlLaw>(const ControlLawSetup&)> make;
};

// The law's values of one gain, one per joint of `setup`; std::invalid_argument naming the law
// when it is missing or has the wrong size.
Eigen::VectorXd GainOf(const ControlLawSetup& setup, const char* name, const std::string& law);

// A gain that counts samples (e.g. a derivative's N): whole numbers >= 1, else
// std::invalid_argument naming the law.
Eigen::VectorXi DerivativeSamples(const Eigen::VectorXd& gain, const std::string& law);

// The registry of laws, filled by FORCESIM_REGISTER_CONTROL_LAW at start-up.
bool RegisterControlLaw(const ControlLawInfo& info);
const ControlLawInfo* FindControlLaw(const std::string& name);  // nullptr when unknown
std::vector<std::string> ControlLawNames();                     // sorted

#define FORCESIM_CONTROL_LAW_CAT2(a, b) a##b
#define FORCESIM_CONTROL_LAW_CAT(a, b) FORCESIM_CONTROL_LAW_CAT2(a, b)
#define FORCESIM_REGISTER_CONTROL_LAW(info_expression)                                                          \
  namespace {                                                                                                   \
  const bool FORCESIM_CONTROL_LAW_CAT(registered_control_law_,                                                  \
                                      __LINE__) = ::forcesim::controllers::RegisterControlLaw(info_expression); \
  }

}  // namespace forcesim::controllers
