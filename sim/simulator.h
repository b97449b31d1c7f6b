// The MuJoCo iCub at 1 kHz: commands in, one SensorFrame (what the robot has) and one
// TruthFrame (what really happened) out per tick, both for the same instant.
//
// Timing of Tick(): with the command set before the call, the simulator computes the
// dynamics at t_k (= time() before the call), samples every sensor and the truth at t_k
// with that command acting, then integrates to t_{k+1}. A controller that reads the frames
// of tick k and sets the command of tick k+1 has the one-sample delay of a real 1 kHz loop.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "sim/actuation_parameters.h"
#include "sim/motor_plant.h"
#include "sim/noise_model.h"
#include "sim/push.h"
#include "sim/robot_layout.h"
#include "sim/sensor_faults.h"
#include "sim/sensor_frame.h"
#include "sim/truth_frame.h"

namespace forcesim::sim {

class Simulator {
 public:
  // Loads an MJCF scene (throws SimError naming the file and element).
  explicit Simulator(const std::string& scene_file, const SensorNoiseSettings& noise = SensorNoiseSettings::Ideal());

  // Resets state, time and the noise stream; the robot starts at the keyframe. Scheduled pushes
  // stay (their times count from the reset); ClearPushes() removes them.
  void Reset(const std::string& keyframe = "home");

  // Actuation. By default every joint has an ideal torque motor (the tendons of the real
  // motors are slack: no friction, no electrics; the hinges keep their reflected armature).
  // UseMotors() puts the brushless motors and their transmissions in the loop (motor_plant.h)
  // with `plant` as the plant's own parameters; from then on the command is a duty per motor.
  void UseMotors(const actuation::ActuationParameters& plant);
  bool has_motors() const { return motors_ != nullptr; }
  const MotorPlant& motors() const { return *motors_; }  // only with has_motors()

  // Ideal actuation: torques [N m], one per joint in layout().joint_names order; MuJoCo clamps
  // them to the effort limits. Throws SimError on a wrong size or a non-finite entry, or when
  // the motors are in the loop.
  void SetJointTorqueCommand(const Eigen::VectorXd& torques);
  // With the motors: PWM duty per motor (MotorPlant order), held until the next call.
  void SetMotorDutyCommand(const Eigen::VectorXd& duty);

  // Faults of the robot's own sensors (sensor_faults.h), applied to sensors() after the noise,
  // never to the truth; their state restarts at Reset().
  void SetSensorFaults(SensorFaults faults) { faults_ = std::move(faults); }
  const SensorFaults& sensor_faults() const { return faults_; }

  // Schedules a push; throws SimError for an unknown link or a non-finite or negative field.
  void AddPush(const Push& push);
  void ClearPushes();

  // One 1 ms step (see the timing note above). Throws SimError with MuJoCo's message when
  // the simulation diverges (NaN, instability, full contact or constraint buffers). The Euler
  // step is explicit throughout (joint damping included), so the truth's ddq(t) is the
  // acceleration that moves the state: dq(t + h) = dq(t) + h ddq(t).
  void Tick();

  const sensors::SensorFrame& sensors() const { return sensors_; }
  const TruthFrame& truth() const { return truth_; }
  double time() const { return data_->time; }  // t of the next tick
  double timestep() const { return model_->opt.timestep; }
  const RobotLayout& layout() const { return layout_; }
  const std::string& scene_file() const { return scene_file_; }
  const NoiseModel& noise() const { return noise_; }
  // The joint positions of the keyframe the last Reset() started from [rad], layout order: the
  // posture the robot was commanded to before the run.
  const Eigen::VectorXd& home_joint_positions() const { return home_joint_positions_; }
  // Gravity in the root link frame at the last Reset() [m/s^2]: for a robot welded to the world,
  // what its mounting makes known.
  const Eigen::Vector3d& gravity_in_root_link() const { return gravity_in_root_link_; }

  // The MuJoCo model and state, for rendering and for tests that set up states directly.
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* mutable_data() { return data_.get(); }
  mjModel* mutable_model() { return model_.get(); }

 private:
  // Throws SimError for a new MuJoCo warning, naming the time of the step it came from.
  void CheckWarnings(double step_start_time);
  void Step1WithCoupledRotorInertia();
  // Takes any non-zero dof_damping (also one set through mutable_model() later) out of the model,
  // to apply it explicitly in Tick(); the model then reads 0. A moved damping stays until a new
  // non-zero value replaces it (setting 0 does not remove it).
  void MoveJointDampingOutOfTheModel();

  std::string scene_file_;
  MjModelPtr model_;
  MjDataPtr data_;
  RobotLayout layout_;
  NoiseModel noise_;
  SensorFaults faults_;
  long tick_ = 0;  // ticks since Reset(); time = tick_ * timestep exactly (no drift)
  std::vector<ResolvedPush> pushes_;
  std::vector<ResolvedPush> active_pushes_;  // capacity reserved when pushes are added
  std::vector<mjtNum> qpos_at_t_, qvel_at_t_;
  std::vector<mjtNum> explicit_joint_damping_;  // [N m s/rad] per dof, applied in Tick()
  std::vector<int> warning_counts_;
  sensors::SensorFrame sensors_;
  TruthFrame truth_;
  Eigen::VectorXd home_joint_positions_;
  std::unique_ptr<MotorPlant> motors_;
  Eigen::Vector3d gravity_in_root_link_ = Eigen::Vector3d::Zero();
};

}  // namespace forcesim::sim
