#include "scenarios/session.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace forcesim::scenarios {
namespace {

sim::Simulator& ResetTo(sim::Simulator& simulator, const std::string& keyframe) {
  simulator.Reset(keyframe);
  return simulator;
}

std::unique_ptr<estimator::EogModel> MakeEstimatorModel(const Scenario& s, const sim::Simulator& simulator) {
  const EstimatorScenarioSettings& es = s.estimator;
  if (!es.enabled) return nullptr;
  RobotDescription description = LoadRobotDescription(es.urdf);
  for (const auto& [link, factor] : es.mass_scale) {
    const int l = description.FindLink(link);
    if (l < 0) throw ScenarioError(s.source + ": estimator.mass_scale." + link + ": unknown link in " + es.urdf);
    description.links[l].mass *= factor;
    description.links[l].inertia_about_com_in_link *= factor;
  }
  return std::make_unique<estimator::EogModel>(
      description, EstimatorOptions(s.robot, es.fixed_base_kinematics, simulator.gravity_in_root_link()));
}

}  // namespace

long PeriodTicks(double period, double timestep) { return std::max(1L, std::lround(period / timestep)); }

Session::Session(const Scenario& scenario)
    : scenario_(scenario),
      simulator_(scenario.scene_file, scenario.noise),
      trajectory_(scenario.references, simulator_.layout().joint_names,
                  ResetTo(simulator_, scenario.keyframe).home_joint_positions()) {
  for (const sim::Push& p : scenario_.pushes) simulator_.AddPush(p);
  const int n = simulator_.layout().num_joints();
  if (scenario_.actuation == Scenario::Actuation::kMotors) {
    // The plant's copy and the controllers' nominal copy of the same parameters.
    simulator_.UseMotors(scenario_.robot.actuation);
    to_duty_ = std::make_unique<controllers::JointTorqueToDuty>(scenario_.robot.actuation, simulator_.layout().joint_names);
    command_.motor_duty = Eigen::VectorXd::Zero(to_duty_->num_motors());
  }
  num_ticks_ = std::max(1L, static_cast<long>(std::llround(scenario_.duration / simulator_.timestep())));

  // Control laws, each on its joints at its period; one command vector they all write into.
  command_.joint_torque = Eigen::VectorXd::Zero(n);
  for (const ControllerSettings& c : scenario_.controllers) {
    const controllers::ControlLawInfo* info = controllers::FindControlLaw(c.law);
    if (!info) throw ScenarioError(scenario_.source + ": controllers: unknown control law '" + c.law + "'");
    LawInstance instance{info->make(c.setup), PeriodTicks(c.setup.period, simulator_.timestep())};
    if (instance.law->output() != controllers::ActuatorCommand::Kind::kJointTorque)
      throw ScenarioError(scenario_.source + ": controllers: law '" + c.law +
                          "' commands motor duty; only joint-torque laws exist so far");
    laws_.push_back(std::move(instance));
  }
  controller_input_.joint_position_reference = Eigen::VectorXd::Zero(n);
  controller_input_.joint_velocity_reference = Eigen::VectorXd::Zero(n);
  controller_input_.virtual_joint_torques = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  start_frame_ = simulator_.sensors();

  // The estimator: its own URDF model, fed with the sensor frame only, at its own period.
  eog_model_ = MakeEstimatorModel(scenario_, simulator_);
  if (eog_model_) {
    const EstimatorScenarioSettings& es = scenario_.estimator;
    estimator_period_ticks_ = PeriodTicks(es.period, simulator_.timestep());
    const sim::SensorNoiseSettings& noise = scenario_.noise;
    estimator::EstimatorSettings settings = estimator::EstimatorSettings::ForSensors(
        noise.encoders.ticks_per_revolution, noise.encoders.sigma, noise.imu.provides_angular_acceleration,
        noise.imu.angular_velocity.sigma, estimator_period_ticks_ * simulator_.timestep());
    settings.SetWindowSearch(es.window_search);
    settings.joint_velocity.max_window = es.velocity_window;
    settings.joint_acceleration.max_window = es.acceleration_window;
    settings.imu_angular_acceleration.max_window = es.imu_window;
    if (es.encoder_threshold) settings.joint_velocity.threshold = settings.joint_acceleration.threshold = *es.encoder_threshold;
    if (es.gyro_threshold) settings.imu_angular_acceleration.threshold = *es.gyro_threshold;
    estimator_ = std::make_unique<estimator::WholeBodyEstimator>(*eog_model_, settings);
    map_ = std::make_unique<SimEstimatorMap>(*eog_model_, simulator_.layout());
  }
  Reset();
}

void Session::Reset() {
  simulator_.Reset(scenario_.keyframe);
  for (LawInstance& l : laws_) l.law->Reset();
  if (estimator_) estimator_->Reset();
  start_frame_.joint_positions = simulator_.home_joint_positions();
  controller_input_.sensors = &start_frame_;
  controller_input_.virtual_joint_torques.setConstant(std::numeric_limits<double>::quiet_NaN());
  controller_input_.virtual_torques_time = -std::numeric_limits<double>::infinity();
  command_.joint_torque.setZero();
  command_.motor_duty.setZero();
  tick_ = 0;
  estimated_this_tick_ = false;
  physics_wall_ = {};
}

void Session::Step() {
  // 1. Controllers: the latest measurements and estimates -> the command of this tick.
  const double t = simulator_.time();
  controller_input_.time = t;
  trajectory_.Evaluate(t, controller_input_.joint_position_reference, controller_input_.joint_velocity_reference);
  for (LawInstance& l : laws_)
    if (tick_ % l.period_ticks == 0) l.law->Update(controller_input_, command_);

  // 2. Actuation (held between the laws' updates).
  if (to_duty_) {
    to_duty_->Convert(command_.joint_torque, command_.motor_duty);
    simulator_.SetMotorDutyCommand(command_.motor_duty);
  } else {
    simulator_.SetJointTorqueCommand(command_.joint_torque);
  }

  // 3. Physics: the sensor and truth frames of t.
  const auto physics_start = std::chrono::steady_clock::now();
  simulator_.Tick();
  physics_wall_ += std::chrono::steady_clock::now() - physics_start;
  controller_input_.sensors = &simulator_.sensors();

  // 4. The estimator at its own rate, from the sensor frame only (the truth only on the oracle path).
  estimated_this_tick_ = estimator_ && tick_ % estimator_period_ticks_ == 0;
  if (estimated_this_tick_) {
    CopySensorFrame(simulator_.sensors(), *map_, estimator_->input());
    if (scenario_.estimator.exact_derivatives) {
      CopyExactDerivatives(simulator_.truth(), *map_, estimator_->input());
      estimator_->UpdateWithExactDerivatives();
    } else {
      estimator_->Update();
    }
    const Eigen::VectorXd& tau = estimator_->data().joint_torques;
    for (size_t j = 0; j < map_->sim_joint_of_estimator_joint.size(); ++j)
      controller_input_.virtual_joint_torques(map_->sim_joint_of_estimator_joint[j]) = tau(j);
    controller_input_.virtual_torques_time = simulator_.sensors().time;
  }
  ++tick_;
}

}  // namespace forcesim::scenarios
