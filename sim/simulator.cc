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
    case mjWARN_INERTIA: return "singular inertia matrix";
    case mjWARN_CONTACTFULL: return "contact buffer full (raise <size nconmax>)";
    case mjWARN_CNSTRFULL: return "constraint buffer full (raise <size njmax>)";
    case mjWARN_VGEOMFULL: return "visual geom buffer full";
    case mjWARN_BADQPOS: return "bad number in qpos";
    case mjWARN_BADQVEL: return "bad number in qvel";
    case mjWARN_BADQACC: return "bad number in qacc (the simulation is unstable)";
    case mjWARN_BADCTRL: return "bad number in ctrl";
    default: return "warning";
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
  warning_counts_.assign(mjNWARNING, 0);
  SizeSensorFrame(layout_, sensors_);
  SizeTruthFrame(model_.get(), layout_, truth_);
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
  CheckWarnings();
}

void Simulator::SetJointTorqueCommand(const Eigen::VectorXd& torques) {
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

  // Position and velocity stages at t: kinematics, contacts, pos/vel sensors.
  mj_step1(m, d);

  // Pushes at t: force at the point, converted to MuJoCo's [force, torque about xipos].
  active_pushes_.clear();
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  for (const ResolvedPush& p : pushes_) {
    if (!p.push.ActiveAt(t)) continue;
    active_pushes_.push_back(p);
    const int b = layout_.link_body[p.link];
    const Eigen::Vector3d point_world = BodyPosition(d, b) + BodyRotation(d, b) * p.push.point_in_link;
    const Eigen::Vector3d arm = point_world - Vec3(d->xipos + 3 * b);
    Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * b) += p.push.force_world;
    Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * b + 3) += p.push.torque_world + arm.cross(p.push.force_world);
  }

  // Acceleration stage at t (force and acceleration sensors, cfrc_*), then integration.
  mj_step2(m, d);
  d->time = static_cast<double>(++tick_) * m->opt.timestep;
  CheckWarnings();

  ReadIdealSensors(d, layout_, qpos_at_t_.data(), sensors_);
  ReadTactileSkin(m, d, layout_, active_pushes_, sensors_.skin);
  sensors_.time = t;
  noise_.Corrupt(sensors_);
  ExtractGroundTruth(m, d, layout_, active_pushes_, qpos_at_t_.data(), qvel_at_t_.data(), truth_);
  truth_.time = t;
}

void Simulator::CheckWarnings() {
  for (int w = 0; w < mjNWARNING; ++w) {
    if (data_->warning[w].number == warning_counts_[w]) continue;
    warning_counts_[w] = data_->warning[w].number;
    if (w == mjWARN_VGEOMFULL) continue;  // a rendering limit, not a simulation problem
    std::ostringstream msg;
    msg << scene_file_ << ": simulation stopped at t = " << data_->time << " s: " << WarningName(w);
    if (!last_mujoco_warning.empty()) msg << " (MuJoCo: " << last_mujoco_warning << ")";
    throw SimError(msg.str());
  }
}

}  // namespace forcesim::sim
