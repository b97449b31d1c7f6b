#include "sim/simulator.h"

#include <cmath>
#include <cstring>
#include <mutex>
#include <sstream>

#include "sim/ground_truth.h"
#include "sim/mujoco_eigen.h"
#include "sim/sensor_readout.h"

namespace forcesim::sim {
namespace {

// MuJoCo reports warnings through a global hook; keep the last message so that a
// divergence can be reported with MuJoCo's own words.
thread_local std::string last_mujoco_warning;

void RecordWarning(const char* message) { last_mujoco_warning = message; }
void ThrowError(const char* message) { throw SimError(std::string("MuJoCo error: ") + message); }

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = RecordWarning;
    mju_user_error = ThrowError;
  });
}

const char* WarningName(int w) {
  switch (w) {
    case mjWARN_INERTIA:
      return "singular inertia matrix";
    case mjWARN_CONTACTFULL:
      return "contact buffer full (raise <size nconmax>)";
    case mjWARN_CNSTRFULL:
      return "constraint buffer full (raise <size njmax>)";
    case mjWARN_VGEOMFULL:
      return "visual geom buffer full";
    case mjWARN_BADQPOS:
      return "bad number in qpos";
    case mjWARN_BADQVEL:
      return "bad number in qvel";
    case mjWARN_BADQACC:
      return "bad number in qacc (the simulation is unstable)";
    case mjWARN_BADCTRL:
      return "bad number in ctrl";
    default:
      return "warning";
  }
}

}  // namespace

Simulator::Simulator(const std::string& scene_file, const SensorNoiseSettings& noise)
    : scene_file_(scene_file), noise_(noise) {
  InstallMujocoHandlers();
  model_ = LoadMujocoModel(scene_file);
  data_.reset(mj_makeData(model_.get()));
  layout_ = DiscoverRobotLayout(model_.get(), scene_file);
  qpos_at_t_.assign(model_->nq, 0);
  qvel_at_t_.assign(model_->nv, 0);
  explicit_joint_damping_.assign(model_->nv, 0);
  MoveJointDampingOutOfTheModel();
  warning_counts_.assign(mjNWARNING, 0);
  SizeSensorFrame(layout_, sensors_);
  noise_.SetNumForceTorqueSensors(layout_.ft.size());
  SizeTruthFrame(model_.get(), layout_, truth_);
  // Ideal joint torques: the motor tendons (those a tendon motor of the same name drives) are
  // slack, without friction; other tendons keep theirs.
  for (int a = 0; a < model_->nu; ++a) {
    if (model_->actuator_trntype[a] != mjTRN_TENDON) continue;
    const int t = model_->actuator_trnid[2 * a];
    const char* tendon = mj_id2name(model_.get(), mjOBJ_TENDON, t);
    const char* actuator = mj_id2name(model_.get(), mjOBJ_ACTUATOR, a);
    if (tendon && actuator && std::string(tendon) == actuator)
      model_->tendon_damping[t] = model_->tendon_frictionloss[t] = 0;
  }
  Reset();
}

void Simulator::UseMotors(const actuation::ActuationParameters& plant) {
  motors_ = std::make_unique<MotorPlant>(model_.get(), layout_, plant);
  // the constraint weights follow the plant's armature (mj_setConst recomputes *_invweight0)
  mj_setConst(model_.get(), data_.get());
  for (int k = 0; k < layout_.num_joints(); ++k) data_->ctrl[layout_.joint_actuator[k]] = 0;
  const int n = motors_->num_motors();
  sensors_.motor_positions = sensors_.motor_currents = sensors_.sampled_at.motors = Eigen::VectorXd::Zero(n);
  MotorTruth& t = truth_.motors;
  t.shaft_angle = t.shaft_speed = t.duty = t.voltage = t.back_emf_voltage = t.current = t.mean_current =
      t.shaft_torque = t.electrical_power = t.mechanical_power = Eigen::VectorXd::Zero(n);
  Reset();
}

void Simulator::Reset(const std::string& keyframe) {
  const int key = mj_name2id(model_.get(), mjOBJ_KEY, keyframe.c_str());
  if (key < 0) throw SimError(scene_file_ + ": <keyframe>: unknown key '" + keyframe + "'");
  mj_resetDataKeyframe(model_.get(), data_.get(), key);
  tick_ = 0;
  data_->time = 0;
  mj_forward(model_.get(), data_.get());
  home_joint_positions_.resize(layout_.num_joints());
  for (int k = 0; k < layout_.num_joints(); ++k) home_joint_positions_(k) = data_->qpos[layout_.joint_qpos_adr[k]];
  gravity_in_root_link_ = BodyRotation(data_.get(), layout_.root_body).transpose() * Vec3(model_->opt.gravity);
  for (int w = 0; w < mjNWARNING; ++w) warning_counts_[w] = data_->warning[w].number;
  noise_.Reset();
  faults_.Reset();
  if (motors_) {
    motors_->Reset();
    for (int k = 0; k < layout_.num_joints(); ++k) data_->ctrl[layout_.joint_actuator[k]] = 0;  // no keyframe ctrl
  }
  CheckWarnings(data_->time);
}

void Simulator::SetMotorDutyCommand(const Eigen::VectorXd& duty) {
  if (!motors_) throw SimError("motor duty command: the scene runs ideal joint torques (call UseMotors first)");
  motors_->SetDuty(duty);
}

void Simulator::SetJointTorqueCommand(const Eigen::VectorXd& torques) {
  if (motors_) throw SimError("joint torque command: the motors are in the loop; command their duty instead");
  if (torques.size() != layout_.num_joints()) {
    std::ostringstream msg;
    msg << "joint torque command: expected " << layout_.num_joints() << " values, got " << torques.size();
    throw SimError(msg.str());
  }
  for (int k = 0; k < layout_.num_joints(); ++k) {
    if (!std::isfinite(torques(k)))
      throw SimError("joint torque command: joint '" + layout_.joint_names[k] + "': expected a finite number");
    data_->ctrl[layout_.joint_actuator[k]] = torques(k);
  }
}

void Simulator::AddPush(const Push& push) {
  const int link = layout_.FindLink(push.link);
  if (link < 0) throw SimError("push: link: unknown robot link '" + push.link + "'");
  if (!push.point_in_link.allFinite() || !push.force_world.allFinite() || !push.torque_world.allFinite())
    throw SimError("push on '" + push.link + "': expected finite point, force and torque");
  if (!(push.duration >= 0) || !std::isfinite(push.start_time))
    throw SimError("push on '" + push.link + "': expected a finite start time and a duration >= 0");
  if (!(push.ramp_time >= 0) || push.ramp_time > push.duration / 2)
    throw SimError("push on '" + push.link + "': expected a ramp time from 0 to half the duration");
  pushes_.push_back({push, link});
  active_pushes_.reserve(pushes_.size());
}

void Simulator::ClearPushes() {
  pushes_.clear();
  active_pushes_.clear();
}

void Simulator::Tick() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const double t = d->time;
  std::memcpy(qpos_at_t_.data(), d->qpos, sizeof(mjtNum) * m->nq);
  std::memcpy(qvel_at_t_.data(), d->qvel, sizeof(mjtNum) * m->nv);

  // Position and velocity stages at t: kinematics, contacts, pos/vel sensors (with the motors,
  // the rotor inertia their couplings reflect enters the mass matrix first).
  MoveJointDampingOutOfTheModel();
  if (motors_) {
    Step1WithCoupledRotorInertia();
  } else {
    mj_step1(m, d);
  }
  // Joint damping as an explicit passive force: MuJoCo 2.2.2's Euler integrates dof_damping
  // implicitly ((M + h D)^-1), so with it in the model qacc would not be the acceleration that
  // moves qvel. Explicit, qvel(t+h) = qvel(t) + h qacc(t) holds exactly.
  for (int i = 0; i < m->nv; ++i) d->qfrc_passive[i] -= explicit_joint_damping_[i] * d->qvel[i];

  // Pushes at t: force at the point, converted to MuJoCo's [force, torque about xipos].
  active_pushes_.clear();
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  for (const ResolvedPush& resolved : pushes_) {
    if (!resolved.push.ActiveAt(t)) continue;
    active_pushes_.push_back(resolved);
    ResolvedPush& p = active_pushes_.back();  // what acts at t (a ramp scales it)
    const double scale = resolved.push.ScaleAt(t);
    p.push.force_world *= scale;
    p.push.torque_world *= scale;
    const int b = layout_.link_body[p.link];
    const Eigen::Vector3d point_world = BodyPosition(d, b) + BodyRotation(d, b) * p.push.point_in_link;
    const Eigen::Vector3d arm = point_world - Vec3(d->xipos + 3 * b);
    Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * b) += p.push.force_world;
    Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * b + 3) += p.push.torque_world + arm.cross(p.push.force_world);
  }

  // Motors at t: duty -> voltage -> current over the step -> shaft torques on the tendons.
  if (motors_) motors_->Actuate(d, qpos_at_t_.data(), qvel_at_t_.data(), m->opt.timestep);

  // Acceleration stage at t (force and acceleration sensors, cfrc_*), then integration.
  mj_step2(m, d);
  d->time = static_cast<double>(++tick_) * m->opt.timestep;
  CheckWarnings(t);

  ReadIdealSensors(d, layout_, qpos_at_t_.data(), sensors_);
  ReadTactileSkin(m, d, layout_, active_pushes_, sensors_.skin);
  if (motors_) {
    sensors_.motor_positions = motors_->shaft_angle();
    sensors_.motor_currents = motors_->current();
  }
  StampSensorFrame(t, sensors_);
  noise_.Corrupt(sensors_);
  faults_.Apply(sensors_, model_->opt.timestep);
  ExtractGroundTruth(m, d, layout_, active_pushes_, qpos_at_t_.data(), qvel_at_t_.data(), truth_);
  truth_.time = t;
  if (motors_) {
    MotorTruth& mt = truth_.motors;
    const MotorPlant& p = *motors_;
    mt.shaft_angle = p.shaft_angle();
    mt.shaft_speed = p.shaft_speed();
    mt.duty = p.duty();
    mt.voltage = p.voltage();
    mt.back_emf_voltage = p.back_emf_voltage();
    mt.current = p.current();
    mt.mean_current = p.mean_current();
    mt.shaft_torque = p.shaft_torque();
    mt.electrical_power = p.voltage().cwiseProduct(p.mean_current());
    mt.mechanical_power = p.shaft_torque().cwiseProduct(p.shaft_speed());
  }
}

// mj_step1 of MuJoCo 2.2.2, with the coupled rotor inertia added to qM after the position stage.
void Simulator::Step1WithCoupledRotorInertia() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  mj_fwdPosition(m, d);
  motors_->AddCoupledRotorInertia(m, d);
  mj_sensorPos(m, d);
  mj_energyPos(m, d);
  mj_fwdVelocity(m, d);
  mj_sensorVel(m, d);
  mj_energyVel(m, d);
}

void Simulator::MoveJointDampingOutOfTheModel() {
  mjModel* m = model_.get();
  for (int i = 0; i < m->nv; ++i) {
    if (m->dof_damping[i] == 0) continue;
    explicit_joint_damping_[i] = m->dof_damping[i];
    m->dof_damping[i] = 0;
  }
}

void Simulator::CheckWarnings(double step_start_time) {
  for (int w = 0; w < mjNWARNING; ++w) {
    if (data_->warning[w].number == warning_counts_[w]) continue;
    warning_counts_[w] = data_->warning[w].number;
    if (w == mjWARN_VGEOMFULL) continue;  // a rendering limit, not a simulation problem
    std::ostringstream msg;
    msg << scene_file_ << ": simulation stopped in the step from t = " << step_start_time << " s: " << WarningName(w);
    if (!last_mujoco_warning.empty()) msg << " (MuJoCo: " << last_mujoco_warning << ")";
    throw SimError(msg.str());
  }
}

}  // namespace forcesim::sim
