// One run of a scenario, stepped tick by tick: the loop that the runner, the benchmarks and the
// tests share. Built once from a scenario (MuJoCo model, simulator, estimator, control laws,
// references); Reset() starts it again without reloading anything.
//
// Step() follows the real robot's order within one 1 ms tick k (time t_k):
//   0. the gravity compensator, when its period is due, updates tau_g from the latest frame;
//   1. each control law whose period is due computes its command from the latest measurements
//      (the sensor frame of tick k-1) and the latest estimates; the others hold theirs;
//   2. actuation: the held command is applied (with the motors, joint torques become duty
//      through the controllers' nominal motor model, joint_torque_to_duty.h, and joint
//      accelerations through the decoupling of thesis eq. 5.25, motor_decoupling.h, with the
//      shaft speeds from the motor hall encoders);
//   3. physics: the simulator integrates to t_{k+1}, producing the sensor and truth frames of t_k;
//   4. the estimator, when its period is due, updates from that sensor frame; its outputs are
//      held until its next update (as the motor boards hold the last virtual torque).
#pragma once

#include <chrono>
#include <memory>
#include <vector>

#include "controllers/board/board_derivative.h"
#include "controllers/board/joint_torque_to_duty.h"
#include "controllers/board/motor_decoupling.h"
#include "controllers/control_law.h"
#include "controllers/gravity_compensator.h"
#include "estimator/contact_detector.h"
#include "estimator/estimation_loop.h"
#include "scenarios/config/scenario.h"
#include "scenarios/session/estimator_bridge.h"
#include "scenarios/session/trajectory.h"
#include "sim/simulator.h"

namespace forcesim::scenarios::session {

class Session {
 public:
  // Throws InputError, sim::SimError or DescriptionError with a clear message.
  explicit Session(const config::Scenario& scenario);

  // Back to t = 0: the simulator at the scenario's keyframe, the estimator's and the control
  // laws' histories cleared, the pushes kept.
  void Reset();
  // One tick (see above). Throws sim::SimError on a divergence, std::invalid_argument when the
  // estimator receives a non-finite measurement.
  void Step();
  bool finished() const { return tick_ >= num_ticks_; }

  // From outside the scenario (a controller or a script in Python), between steps:
  // A push, its start time counted like the scenario's pushes ([s] from Reset(); kept by Reset()).
  // Throws sim::SimError naming the link or the value it rejects.
  void AddPush(const sim::Push& push) { simulator_.AddPush(push); }
  // Joint torques [N m] for the listed joints (robot joint order) in place of their laws'
  // commands, from the next Step() on and held until changed; the other joints keep their laws.
  // Throws std::invalid_argument for an unknown or repeated joint, a size mismatch, a non-finite
  // torque, or a joint whose law commands joint accelerations (its motors take the decoupled input).
  void SetJointTorqueOverride(const std::vector<int>& joints, const Eigen::VectorXd& torques);
  void ClearJointTorqueOverride() { override_joints_.clear(); }
  const std::vector<int>& joint_torque_override_joints() const { return override_joints_; }
  // The same for joints whose law commands joint accelerations [rad/s^2] (the decoupled input y of
  // eq. 5.24, turned into duty by eq. 5.25); throws for a joint whose law commands torques.
  void SetJointAccelerationOverride(const std::vector<int>& joints, const Eigen::VectorXd& accelerations);
  void ClearJointAccelerationOverride() { acceleration_override_joints_.clear(); }

  long tick() const { return tick_; }  // ticks stepped since Reset()
  long num_ticks() const { return num_ticks_; }
  double timestep() const { return simulator_.timestep(); }

  const config::Scenario& scenario() const { return scenario_; }
  const robot::RobotConfig& robot() const { return scenario_.robot; }
  const sim::Simulator& simulator() const { return simulator_; }
  const sim::RobotLayout& layout() const { return simulator_.layout(); }
  // Of the last Step(): what the robot measured and what really happened, at the same instant.
  const sensors::SensorFrame& sensors() const { return simulator_.sensors(); }
  const sim::TruthFrame& truth() const { return simulator_.truth(); }
  // What the control laws saw and commanded in the last Step(): the held virtual torques and
  // tau_g, the references and the time of that step (the estimator's newest torques reach the laws
  // at the next step, as on the robot); the encoder readings they used are law_joint_positions()
  // (input.sensors points at the simulator's newest frame once Step() returns).
  const controllers::ControllerInput& controller_input() const { return controller_input_; }
  const Eigen::VectorXd& law_joint_positions() const { return law_joint_positions_; }
  const controllers::ActuatorCommand& command() const { return command_; }

  bool has_estimator() const { return estimation_ != nullptr; }
  // Only with has_estimator(): the estimator, its model and the index maps to the simulator.
  const estimator::EogModel& estimator_model() const { return *eog_model_; }
  const estimator::WholeBodyEstimator& estimator() const { return estimation_->estimator(); }
  const SimEstimatorMap& estimator_map() const { return *map_; }
  // The estimator published in the last Step() (its outputs are that tick's, not held ones): it
  // updated, and its start-up F/T offset calibration, if any, is over.
  bool estimated_this_tick() const { return estimated_this_tick_; }
  // The start-up F/T offset calibration (estimator order); null when the scenario runs none.
  // The scheduled recalibrations of the F/T offsets (empty without the estimator).
  const std::vector<estimator::FtOffsetRecalibration>& ft_offset_recalibrations() const {
    static const std::vector<estimator::FtOffsetRecalibration> none;
    return estimation_ ? estimation_->recalibrations() : none;
  }
  size_t ft_offset_recalibrations_not_reached() const {
    return estimation_ ? estimation_->scheduled_recalibrations_not_reached() : 0;
  }
  const estimator::FtOffsetCalibration* ft_offset_calibration() const {
    return estimation_ ? estimation_->ft_offset_calibration() : nullptr;
  }
  double ft_offset_calibration_start() const {
    return estimation_ ? estimation_->schedule().ft_offset_calibration_start : 0.0;
  }
  // When the longest differentiator window has filled [s]: the estimator's derivatives are its
  // own from then on.
  double differentiators_filled_time() const { return differentiators_filled_time_; }
  long estimator_period_ticks() const { return estimation_ ? estimation_->schedule().period_samples : 1; }

  // Contact detection at the F/T sensors (estimator order), updated with the estimator; null
  // when the scenario runs none.
  const estimator::ContactDetector* contact_detector() const { return contact_detector_.get(); }

  // Wall time spent in the physics (simulator ticks: physics + sensor and truth frames) [s].
  double physics_wall_seconds() const { return std::chrono::duration<double>(physics_wall_).count(); }

 private:
  struct LawInstance {
    std::unique_ptr<controllers::ControlLaw> law;
    long period_ticks = 1;
    controllers::ActuatorCommand::Kind output;
    const config::ControllerSettings* settings = nullptr;  // in scenario_
    size_t next_change = 0;                                // of settings->schedule
  };
  // Construction, in order.
  void SetUpMotors();
  void SetUpSensorFaults();
  void SetUpControlLaws();
  void SetUpMotorCommands();
  void SetUpControllerInput();
  void SetUpEstimator();
  // Step(), in order.
  void DeliverEstimates();
  void UpdateGravityCompensation();
  void UpdateControlLaws();
  void ApplyGainChanges(double time);
  void Actuate();
  void UpdateEstimator();
  void PublishEstimates();
  void RecalibrateWhenQuiet(double now);

  config::Scenario scenario_;
  sim::Simulator simulator_;
  JointTrajectory trajectory_;
  std::vector<LawInstance> laws_;
  std::unique_ptr<board::JointTorqueToDuty> to_duty_;   // with the motors: the nominal model
  std::unique_ptr<board::MotorDecoupling> decoupling_;  // with joint-acceleration laws
  // The controllers' own model of the links (the robot configuration's URDF, loaded once, never
  // the estimator's possibly mass-scaled copy).
  const estimator::RobotDescription& NominalUrdf();
  std::unique_ptr<estimator::RobotDescription> nominal_urdf_;
  std::vector<bool> motor_decoupled_;  // per motor: its law commands joint accelerations
  std::vector<controllers::ActuatorCommand::Kind> law_output_of_joint_;  // per joint, its law's command
  std::vector<int> override_joints_;               // joints whose torque comes from outside (SetJointTorqueOverride)
  Eigen::VectorXd override_torques_;               // [N m], one per override joint
  std::vector<int> acceleration_override_joints_;  // (SetJointAccelerationOverride)
  Eigen::VectorXd override_accelerations_;         // [rad/s^2]
  void CheckOverride(const char* what, const std::vector<int>& joints, const Eigen::VectorXd& values,
                     controllers::ActuatorCommand::Kind kind) const;
  std::unique_ptr<controllers::GravityCompensator> gravity_compensator_;
  long gravity_period_ticks_ = 1, next_gravity_tick_ = 0;
  std::unique_ptr<board::BoardDerivative> shaft_speed_;  // from the hall encoders
  Eigen::VectorXd duty_from_torque_, duty_decoupled_, load_torque_, zero_speed_;
  Eigen::VectorXd motor_encoder_joint_positions_;  // q_j = G^-1 theta_m of the halls, robot joint order
  std::unique_ptr<estimator::EogModel> eog_model_;
  // the estimator at its period, with its start-up F/T offset calibration (estimation_loop.h)
  std::unique_ptr<estimator::EstimationLoop> estimation_;
  std::unique_ptr<SimEstimatorMap> map_;
  std::unique_ptr<estimator::ContactDetector> contact_detector_;
  std::vector<double> quiet_since_;  // per F/T sensor (detector order) [s] (recalibrate_when_quiet)
  std::vector<bool> not_quiet_;      // per F/T sensor, scratch
  double last_quiet_recalibration_ = 0;
  double differentiators_filled_time_ = 0;  // [s]
  long num_ticks_ = 0;
  long tick_ = 0;
  bool estimated_this_tick_ = false;
  sensors::SensorFrame start_frame_;     // the controllers' "latest measurements" before the first tick
  sensors::SensorFrame law_frame_;       // the latest measurements as the laws see them (HoldLastValid)
  Eigen::VectorXd law_joint_positions_;  // the encoders the laws used in the last Step()
  // The estimator's newest torques, delivered to the laws at the next Step().
  Eigen::VectorXd delivered_torques_;
  double delivered_time_ = 0;
  bool delivery_pending_ = false;
  controllers::ControllerInput controller_input_;
  controllers::ActuatorCommand command_;
  std::chrono::steady_clock::duration physics_wall_{};
};

// A period [s] as a whole number of simulation steps (the scenario loader has checked it).
long PeriodTicks(double period, double timestep);

}  // namespace forcesim::scenarios::session