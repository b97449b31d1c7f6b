#include "scenarios/session/session.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "models/robot_config/input_error.h"
#include "scenarios/session/model_errors.h"

namespace forcesim::scenarios::session {
namespace {

sim::Simulator& ResetTo(sim::Simulator& simulator, const std::string& keyframe) {
  simulator.Reset(keyframe);
  return simulator;
}

std::unique_ptr<estimator::EogModel> MakeEstimatorModel(const config::Scenario& s, const sim::Simulator& simulator) {
  const config::EstimatorScenarioSettings& es = s.estimator;
  if (!es.enabled) return nullptr;
  estimator::RobotDescription description = estimator::LoadRobotDescription(es.urdf);
  ApplyModelErrors(es, s.source, description);
  try {
    return std::make_unique<estimator::EogModel>(
        description, robot::EstimatorOptions(s.robot, es.fixed_base_kinematics, simulator.gravity_in_root_link()));
  } catch (const std::exception& e) {  // a URDF that loads but lacks the robot's frames
    throw robot::InputError(s.source + ": estimator.urdf: " + e.what() + "; expected a model with the frames that " +
                            s.robot.source + " names (F/T sensors, IMU, default contacts)");
  }
}

}  // namespace

// The frame the laws and the gravity compensator see: the sensors', with every value that is not
// finite (a faulty sensor: sim/sensor_faults.h) held at its last finite one, as the estimator's
// input checks do for its own input, so that no NaN reaches a command. Allocation-free once sized.
void HoldLastValid(const sensors::SensorFrame& in, sensors::SensorFrame& held) {
  auto hold = [](double x, double& last) {
    if (std::isfinite(x)) last = x;
  };
  held.time = in.time;
  for (size_t i = 0; i < in.ft.size(); ++i)
    for (int k = 0; k < 3; ++k)
      hold(in.ft[i].force(k), held.ft[i].force(k)), hold(in.ft[i].torque(k), held.ft[i].torque(k));
  for (int k = 0; k < 3; ++k) {
    hold(in.imu.angular_velocity(k), held.imu.angular_velocity(k));
    hold(in.imu.linear_acceleration(k), held.imu.linear_acceleration(k));
    hold(in.imu.angular_acceleration(k), held.imu.angular_acceleration(k));
  }
  held.imu.has_angular_acceleration = in.imu.has_angular_acceleration;
  for (Eigen::Index j = 0; j < in.joint_positions.size(); ++j) hold(in.joint_positions(j), held.joint_positions(j));
  for (Eigen::Index m = 0; m < in.motor_positions.size(); ++m) hold(in.motor_positions(m), held.motor_positions(m));
  for (Eigen::Index m = 0; m < in.motor_currents.size(); ++m) hold(in.motor_currents(m), held.motor_currents(m));
  held.skin = in.skin;
}

long PeriodTicks(double period, double timestep) { return std::max(1L, std::lround(period / timestep)); }

Session::Session(const config::Scenario& scenario)
    : scenario_(scenario),
      simulator_(scenario.scene_file, scenario.noise),
      trajectory_(scenario.references, simulator_.layout().joint_names,
                  ResetTo(simulator_, scenario.keyframe).home_joint_positions()) {
  for (const sim::Push& p : scenario_.pushes) simulator_.AddPush(p);
  SetUpMotors();
  SetUpSensorFaults();
  num_ticks_ = std::max(1L, static_cast<long>(std::llround(scenario_.duration / simulator_.timestep())));
  SetUpControlLaws();
  if (to_duty_) SetUpMotorCommands();
  SetUpControllerInput();
  SetUpEstimator();
  Reset();
}

// With the motors, the plant's copy (scaled where the scenario says) and the controllers'
// nominal copy.
void Session::SetUpMotors() {
  const int n = simulator_.layout().num_joints();
  if (scenario_.actuation == config::Scenario::Actuation::kMotors) {
    actuation::ActuationParameters plant = scenario_.robot.actuation;
    for (actuation::BrushlessMotorParameters& m : plant.motors)
      for (const auto& [parameter, factor] : scenario_.plant_scale) m.*parameter *= factor;
    simulator_.UseMotors(plant);
    to_duty_ = std::make_unique<board::JointTorqueToDuty>(scenario_.robot.actuation, simulator_.layout().joint_names);
  }
  command_ = controllers::ActuatorCommand::Idle(n, to_duty_ ? to_duty_->num_motors() : 0);
  // the loader checks this too; a scenario edited in code may not
  if (scenario_.estimator.enabled &&
      scenario_.estimator.joint_positions != config::EstimatorScenarioSettings::JointPositions::kJointEncoders &&
      !to_duty_)
    throw robot::InputError(
        scenario_.source +
        ": estimator.joint_positions: the motor encoders need the motors in the loop (actuation: motors)");
}

// The scenario's sensor faults on the simulator's frame (checked by the loader; a scenario edited
// in code is checked here).
void Session::SetUpSensorFaults() {
  if (scenario_.faults.empty()) return;
  sim::SensorChannelNames names;
  for (const sim::ForceTorqueSensorLayout& ft : simulator_.layout().ft) names.ft_sensors.push_back(ft.name);
  names.joints = simulator_.layout().joint_names;
  if (simulator_.has_motors()) names.motors = simulator_.motors().motor_names();
  try {
    simulator_.SetSensorFaults(sim::SensorFaults(scenario_.faults, names, scenario_.noise.seed));
  } catch (const std::invalid_argument& e) {
    throw robot::InputError(scenario_.source + ": faults: " + e.what());
  }
}

// Control laws, each on its joints at its period; one command vector they all write into.
void Session::SetUpControlLaws() {
  law_output_of_joint_.assign(simulator_.layout().num_joints(), controllers::ActuatorCommand::Kind::kJointTorque);
  for (const config::ControllerSettings& c : scenario_.controllers) {
    const controllers::ControlLawInfo* info = controllers::FindControlLaw(c.law);
    if (!info) throw robot::InputError(scenario_.source + ": controllers: unknown control law '" + c.law + "'");
    // the loader checks that its output suits the actuation; a scenario edited in code may not
    if (info->output == controllers::ActuatorCommand::Kind::kMotorDuty ||
        (info->output == controllers::ActuatorCommand::Kind::kJointAcceleration && !to_duty_))
      throw robot::InputError(scenario_.source + ": controllers: law '" + c.law +
                              "' does not suit the scenario's actuation");
    laws_.push_back({info->make(c.setup), PeriodTicks(c.setup.period, simulator_.timestep()), info->output, &c, 0});
    for (int j : c.setup.joints) law_output_of_joint_[j] = info->output;
    // the loader has checked the scheduled gains against the law's spec; a law must honour them
    for (const config::ControllerSettings::GainChange& change : c.schedule)
      for (const auto& [name, values] : change.gains) {
        try {
          laws_.back().law->SetGain(name, c.setup.gains.at(name));  // a dry run with the initial values
        } catch (const std::invalid_argument& e) {
          throw robot::InputError(scenario_.source + ": controllers: law '" + c.law + "': " + e.what());
        }
      }
  }
}

// Per motor, how its law's command becomes duty (joint torques through the nominal motor model,
// joint accelerations through the decoupling of eq. 5.25); a transmission's joints share one kind.
void Session::SetUpMotorCommands() {
  const int n = simulator_.layout().num_joints();
  std::vector<controllers::ActuatorCommand::Kind> kind_of_joint(n, controllers::ActuatorCommand::Kind::kJointTorque);
  for (size_t i = 0; i < laws_.size(); ++i)
    for (int j : scenario_.controllers[i].setup.joints) kind_of_joint[j] = laws_[i].output;
  const actuation::Transmission& t = simulator_.motors().transmission();
  motor_decoupled_.assign(t.num_motors(), false);
  bool any = false;
  for (const actuation::Transmission::Block& b : t.blocks()) {
    const auto kind = kind_of_joint[b.joints[0]];
    for (int j : b.joints)
      if (kind_of_joint[j] != kind)
        throw robot::InputError(
            scenario_.source + ": controllers: joints '" + simulator_.layout().joint_names[b.joints[0]] + "' and '" +
            simulator_.layout().joint_names[j] +
            "' share motors through a coupling; expected one kind of law (torque or acceleration) on both");
    for (size_t r = 0; r < b.joints.size(); ++r)
      motor_decoupled_[b.first_motor + r] = kind == controllers::ActuatorCommand::Kind::kJointAcceleration;
    any |= kind == controllers::ActuatorCommand::Kind::kJointAcceleration;
  }
  if (any) {
    decoupling_ = std::make_unique<board::MotorDecoupling>(
        scenario_.robot.actuation, simulator_.layout().joint_names, scenario_.decoupling,
        scenario_.decoupling.reflected_link_inertia ? &NominalUrdf() : nullptr, simulator_.timestep());
  }
  const int n_m = t.num_motors();
  duty_from_torque_ = duty_decoupled_ = Eigen::VectorXd::Zero(n_m);
  shaft_speed_ = std::make_unique<board::BoardDerivative>(
      Eigen::VectorXi::Constant(n_m, scenario_.decoupling.shaft_speed_samples), simulator_.timestep());
  load_torque_ = Eigen::VectorXd::Zero(n);
  zero_speed_ = Eigen::VectorXd::Zero(n_m);
  motor_encoder_joint_positions_ = Eigen::VectorXd::Zero(n);
}

// What the laws read besides the sensors: references, tau_g (with the gravity compensator) and
// the estimator's virtual torques (NaN until its first delivery).
void Session::SetUpControllerInput() {
  const int n = simulator_.layout().num_joints();
  controller_input_.joint_acceleration_reference = Eigen::VectorXd::Zero(n);
  controller_input_.gravity_torques = Eigen::VectorXd::Zero(n);
  if (scenario_.gravity_compensation.enabled) {
    gravity_period_ticks_ = PeriodTicks(scenario_.gravity_compensation.period, simulator_.timestep());
    gravity_compensator_ = std::make_unique<controllers::GravityCompensator>(
        std::make_unique<estimator::EogModel>(
            NominalUrdf(), robot::EstimatorOptions(scenario_.robot, scenario_.gravity_compensation.fixed_base,
                                                   simulator_.gravity_in_root_link())),
        simulator_.layout().joint_names);
  }
  controller_input_.joint_position_reference = Eigen::VectorXd::Zero(n);
  controller_input_.joint_velocity_reference = Eigen::VectorXd::Zero(n);
  controller_input_.virtual_joint_torques = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  delivered_torques_ = controller_input_.virtual_joint_torques;
  law_joint_positions_ = Eigen::VectorXd::Zero(n);
  start_frame_ = simulator_.sensors();
  law_frame_ = start_frame_;
  law_frame_.skin.reserve(simulator_.sensors().skin.capacity());  // copied each tick without allocating
}

// The estimator: its own URDF model, fed with the sensor frame only, at its own period.
void Session::SetUpEstimator() {
  eog_model_ = MakeEstimatorModel(scenario_, simulator_);
  if (eog_model_) {
    const config::EstimatorScenarioSettings& es = scenario_.estimator;
    const long period_ticks = PeriodTicks(es.period, simulator_.timestep());
    const sim::SensorNoiseSettings& noise = scenario_.noise;
    estimator::EstimatorSettings settings = estimator::EstimatorSettings::ForSensors(
        noise.encoders.ticks_per_revolution, noise.encoders.sigma, noise.imu.provides_angular_acceleration,
        noise.imu.GyroOutputSigma(simulator_.timestep()), period_ticks * simulator_.timestep());
    settings.SetWindowSearch(es.window_search);
    settings.joint_velocity.max_window = es.velocity_window;
    settings.joint_acceleration.max_window = es.acceleration_window;
    settings.imu_angular_acceleration.max_window = es.imu_window;
    if (es.encoder_threshold)
      settings.joint_velocity.threshold = settings.joint_acceleration.threshold = *es.encoder_threshold;
    if (es.gyro_threshold) settings.imu_angular_acceleration.threshold = *es.gyro_threshold;
    settings.max_sample_age = es.max_sample_age;
    settings.front_end = es.front_end;
    settings.low_pass = es.low_pass;
    if (noise.ft.bits > 0)  // the converter's range, which the robot's software knows: its saturation
      settings.ft_full_scale.assign(eog_model_->ft_sensors().size(),
                                    spatial::Wrench{noise.ft.force_full_scale, noise.ft.torque_full_scale});
    const int longest_window = std::max({es.velocity_window, es.acceleration_window, es.imu_window});
    differentiators_filled_time_ = longest_window * period_ticks * simulator_.timestep();
    estimator::EstimationSchedule schedule;
    schedule.period_samples = period_ticks;
    schedule.ft_offset_calibration_samples = es.ft_offset_calibration_samples;
    schedule.ft_offset_calibration_start = es.ft_offset_calibration_start.value_or(differentiators_filled_time_);
    schedule.ft_offset_recalibration_times = es.ft_offset_recalibration_times;
    estimation_ = std::make_unique<estimator::EstimationLoop>(*eog_model_, settings, schedule);
    map_ = std::make_unique<SimEstimatorMap>(*eog_model_, simulator_.layout());
    if (scenario_.contact_detection)
      contact_detector_ = std::make_unique<estimator::ContactDetector>(
          static_cast<int>(eog_model_->ft_sensors().size()), scenario_.contact_detector,
          period_ticks * simulator_.timestep());
    quiet_since_.assign(eog_model_->ft_sensors().size(), 0.0);
    not_quiet_.assign(eog_model_->ft_sensors().size(), false);
  }
}

const estimator::RobotDescription& Session::NominalUrdf() {
  if (!nominal_urdf_)
    nominal_urdf_ =
        std::make_unique<estimator::RobotDescription>(estimator::LoadRobotDescription(scenario_.robot.estimator_urdf));
  return *nominal_urdf_;
}

void Session::Reset() {
  simulator_.Reset(scenario_.keyframe);
  for (LawInstance& l : laws_) {
    l.law->Reset();
    // back to the initial gains of the changed ones
    for (const config::ControllerSettings::GainChange& change : l.settings->schedule)
      for (const auto& [name, values] : change.gains) l.law->SetGain(name, l.settings->setup.gains.at(name));
    l.next_change = 0;
  }
  if (estimation_) estimation_->Reset();
  if (contact_detector_) contact_detector_->Reset();
  std::fill(quiet_since_.begin(), quiet_since_.end(), 0.0);
  last_quiet_recalibration_ = 0;
  start_frame_.joint_positions = simulator_.home_joint_positions();
  law_frame_.joint_positions = start_frame_.joint_positions;  // the laws' last valid values before the
  law_frame_.imu = start_frame_.imu;                          // first tick
  controller_input_.sensors = &start_frame_;
  controller_input_.virtual_joint_torques.setConstant(std::numeric_limits<double>::quiet_NaN());
  controller_input_.gravity_torques.setZero();
  next_gravity_tick_ = 0;
  controller_input_.virtual_torques_time = -std::numeric_limits<double>::infinity();
  delivery_pending_ = false;
  delivered_torques_.setConstant(std::numeric_limits<double>::quiet_NaN());
  law_joint_positions_ = start_frame_.joint_positions;
  command_.joint_torque.setZero();
  command_.motor_duty.setZero();
  command_.joint_acceleration.setZero();
  command_.joint_fallback.setZero();
  command_.desired_torque.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (shaft_speed_) shaft_speed_->Reset();
  if (decoupling_) decoupling_->Reset();
  tick_ = 0;
  estimated_this_tick_ = false;
  physics_wall_ = {};
}

void Session::ApplyGainChanges(double time) {
  // a change at `time` acts from the first tick at or after it (1e-9 s for the round-off of t)
  for (LawInstance& l : laws_) {
    const auto& schedule = l.settings->schedule;
    while (l.next_change < schedule.size() && schedule[l.next_change].time <= time + 1e-9) {
      for (const auto& [name, values] : schedule[l.next_change].gains) l.law->SetGain(name, values);
      ++l.next_change;
    }
  }
}

void Session::Step() {
  DeliverEstimates();
  UpdateGravityCompensation();
  UpdateControlLaws();
  Actuate();
  // 3. Physics: the sensor and truth frames of t.
  const auto physics_start = std::chrono::steady_clock::now();
  simulator_.Tick();
  physics_wall_ += std::chrono::steady_clock::now() - physics_start;
  HoldLastValid(simulator_.sensors(), law_frame_);
  controller_input_.sensors = &law_frame_;
  UpdateEstimator();
  if (estimated_this_tick_) PublishEstimates();
  ++tick_;
}

// The estimator's torques of the last tick reach the boards.
void Session::DeliverEstimates() {
  if (!delivery_pending_) return;
  controller_input_.virtual_joint_torques = delivered_torques_;  // same size: no allocation
  controller_input_.virtual_torques_time = delivered_time_;
  delivery_pending_ = false;
}

// 0. The gravity compensator at its period, from the latest frame (eq. 6.5).
void Session::UpdateGravityCompensation() {
  if (!gravity_compensator_ || tick_ < next_gravity_tick_ || controller_input_.sensors == &start_frame_) return;
  controller_input_.gravity_torques = gravity_compensator_->Compute(controller_input_.sensors->joint_positions,
                                                                    controller_input_.sensors->imu.linear_acceleration);
  next_gravity_tick_ = tick_ + gravity_period_ticks_;  // from the first real frame on, every period
}

// 1. Controllers: the latest measurements and estimates -> the command of this tick.
void Session::UpdateControlLaws() {
  const double t = simulator_.time();
  controller_input_.time = t;
  trajectory_.Evaluate(std::max(0.0, t - scenario_.trajectory_start), controller_input_.joint_position_reference,
                       controller_input_.joint_velocity_reference, controller_input_.joint_acceleration_reference);
  if (t < scenario_.trajectory_start) {  // held at the start values
    controller_input_.joint_velocity_reference.setZero();
    controller_input_.joint_acceleration_reference.setZero();
  }
  ApplyGainChanges(t);
  for (LawInstance& l : laws_)
    if (tick_ % l.period_ticks == 0) l.law->Update(controller_input_, command_);
  for (size_t k = 0; k < override_joints_.size(); ++k)
    command_.joint_torque(override_joints_[k]) = override_torques_(k);
  for (size_t k = 0; k < acceleration_override_joints_.size(); ++k)
    command_.joint_acceleration(acceleration_override_joints_[k]) = override_accelerations_(k);
  law_joint_positions_ = controller_input_.sensors->joint_positions;  // for the outputs
}

// An override's joints and values: known, once each, finite, and driven by a law of that kind.
void Session::CheckOverride(const char* what, const std::vector<int>& joints, const Eigen::VectorXd& values,
                            controllers::ActuatorCommand::Kind kind) const {
  const sim::RobotLayout& layout = simulator_.layout();
  const std::string prefix = std::string("joint ") + what + " override: ";
  if (static_cast<Eigen::Index>(joints.size()) != values.size())
    throw std::invalid_argument(prefix + std::to_string(joints.size()) + " joints but " +
                                std::to_string(values.size()) + " values; expected one per joint");
  std::vector<bool> seen(layout.num_joints(), false);
  for (size_t k = 0; k < joints.size(); ++k) {
    const int j = joints[k];
    if (j < 0 || j >= layout.num_joints())
      throw std::invalid_argument(prefix + "joint index " + std::to_string(j) + " is not one of the " +
                                  std::to_string(layout.num_joints()) + " joints");
    const std::string& name = layout.joint_names[j];
    if (seen[j]) throw std::invalid_argument(prefix + "joint '" + name + "' given twice");
    seen[j] = true;
    if (!std::isfinite(values(static_cast<Eigen::Index>(k))))
      throw std::invalid_argument(prefix + "joint '" + name + "': expected a finite " + what);
    const bool torque_law = law_output_of_joint_[j] == controllers::ActuatorCommand::Kind::kJointTorque;
    if (kind == controllers::ActuatorCommand::Kind::kJointTorque && !torque_law)
      throw std::invalid_argument(prefix + "joint '" + name +
                                  "' is driven by a law of joint accelerations (its motors take the decoupled input, "
                                  "eq. 5.25); expected a joint whose law commands joint torques");
    if (kind == controllers::ActuatorCommand::Kind::kJointAcceleration && torque_law)
      throw std::invalid_argument(prefix + "joint '" + name +
                                  "' is driven by a law of joint torques; expected a joint whose law commands joint "
                                  "accelerations (position, impedance, torque)");
  }
}

void Session::SetJointTorqueOverride(const std::vector<int>& joints, const Eigen::VectorXd& torques) {
  CheckOverride("torque", joints, torques, controllers::ActuatorCommand::Kind::kJointTorque);
  override_joints_ = joints;
  override_torques_ = torques;
}

void Session::SetJointAccelerationOverride(const std::vector<int>& joints, const Eigen::VectorXd& accelerations) {
  CheckOverride("acceleration", joints, accelerations, controllers::ActuatorCommand::Kind::kJointAcceleration);
  acceleration_override_joints_ = joints;
  override_accelerations_ = accelerations;
}

// 2. Actuation (held between the laws' updates): duty per motor, or the ideal joint torques.
void Session::Actuate() {
  if (!to_duty_) {
    simulator_.SetJointTorqueCommand(command_.joint_torque);
    return;
  }
  to_duty_->Convert(command_.joint_torque, duty_from_torque_);
  if (decoupling_) {
    // shaft speeds from the motor hall encoders (the boards' derivative), from the first real frame on
    const sensors::SensorFrame& s = *controller_input_.sensors;
    const Eigen::VectorXd* speed = &zero_speed_;
    if (&s != &start_frame_) speed = &shaft_speed_->Update(s.motor_positions);
    // the load term uses the estimator's held virtual torques where they are known
    for (Eigen::Index j = 0; j < load_torque_.size(); ++j) {
      const double tau = controller_input_.virtual_joint_torques(j);
      load_torque_(j) = std::isfinite(tau) ? tau : 0.0;
    }
    decoupling_->Compute(command_.joint_acceleration, s.joint_positions, *speed, load_torque_, duty_decoupled_);
  }
  for (Eigen::Index k = 0; k < command_.motor_duty.size(); ++k)
    command_.motor_duty(k) = motor_decoupled_[k] ? duty_decoupled_(k) : duty_from_torque_(k);
  simulator_.SetMotorDutyCommand(command_.motor_duty);
}

// 4. The estimator at its own rate, from the sensor frame only (the truth only on the oracle path).
void Session::UpdateEstimator() {
  estimated_this_tick_ = estimation_ && estimation_->IsDue(tick_);
  if (!estimated_this_tick_) return;
  estimator::EogMeasurements& in = estimation_->input();
  CopySensorFrame(simulator_.sensors(), *map_, in);
  if (scenario_.estimator.joint_positions != config::EstimatorScenarioSettings::JointPositions::kJointEncoders) {
    // the joint angles the motors' hall encoders imply, alone or averaged with the joint encoders
    const sensors::SensorFrame& s = simulator_.sensors();
    simulator_.motors().transmission().JointAnglesFromMotorAngles(s.motor_positions, motor_encoder_joint_positions_);
    const bool mean = scenario_.estimator.joint_positions == config::EstimatorScenarioSettings::JointPositions::kMean;
    for (size_t j = 0; j < map_->sim_joint_of_estimator_joint.size(); ++j) {
      const int k = map_->sim_joint_of_estimator_joint[j];
      const double from_motors = motor_encoder_joint_positions_(k);
      in.q(static_cast<Eigen::Index>(j)) = mean ? 0.5 * (from_motors + s.joint_positions(k)) : from_motors;
    }
    in.q_sampled_at.setConstant(std::numeric_limits<double>::quiet_NaN());  // through the couplings: not checked
  }
  const bool exact = scenario_.estimator.exact_derivatives;
  if (exact) CopyExactDerivatives(simulator_.truth(), *map_, in);
  estimated_this_tick_ =
      estimation_->Update(simulator_.sensors().time, exact ? estimator::EstimationLoop::Derivatives::kExact
                                                           : estimator::EstimationLoop::Derivatives::kDifferentiated);
}

// The torques reach the controllers at the next tick unless the scenario has cut the link; the
// contact detector sees this update's residuals.
void Session::PublishEstimates() {
  const double now = simulator_.sensors().time;
  bool delivered = true;
  for (const auto& [start, duration] : scenario_.estimator.outages)
    delivered = delivered && !(now >= start - 1e-12 && now < start + duration - 1e-12);
  if (delivered) {
    const Eigen::VectorXd& tau = estimation_->estimator().data().joint_torques;
    for (size_t j = 0; j < map_->sim_joint_of_estimator_joint.size(); ++j)
      delivered_torques_(map_->sim_joint_of_estimator_joint[j]) = tau(j);
    delivered_time_ = now;
    delivery_pending_ = true;
  }
  if (contact_detector_) {
    contact_detector_->Update(estimation_->estimator().measurements().ft, estimation_->estimator().data().predicted_ft);
    RecalibrateWhenQuiet(now);
  }
}

// The calib service called when the detector, calibrated, has seen no contact on a sensor for the
// scenario's window, at most once per interval (never while a recalibration is under way); the
// sensors not quiet that long keep their offsets.
void Session::RecalibrateWhenQuiet(double now) {
  const config::EstimatorScenarioSettings::QuietRecalibration& quiet = scenario_.estimator.recalibrate_when_quiet;
  if (quiet.window <= 0) return;
  const std::vector<bool>& contact = contact_detector_->contact();
  bool any_quiet = false;
  for (size_t i = 0; i < contact.size(); ++i) {
    if (!contact_detector_->calibrated() || contact[i] || estimation_->recalibrating()) quiet_since_[i] = now;
    not_quiet_[i] = now - quiet_since_[i] < quiet.window - 1e-12;
    any_quiet = any_quiet || !not_quiet_[i];
  }
  if (!any_quiet || now - last_quiet_recalibration_ < quiet.interval - 1e-12) return;
  estimation_->RequestRecalibration(not_quiet_);
  last_quiet_recalibration_ = now;
}

}  // namespace forcesim::scenarios::session