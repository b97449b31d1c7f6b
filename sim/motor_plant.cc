#include "sim/motor_plant.h"

#include <cmath>
#include <string>

#include "sim/brushless_motor.h"

namespace forcesim::sim {

MotorPlant::MotorPlant(mjModel* m, const RobotLayout& layout, const actuation::ActuationParameters& parameters)
    : transmission_([&] {
        try {
          return actuation::Transmission(parameters, layout.joint_names);
        } catch (const std::invalid_argument& e) {
          throw SimError(layout.scene_file + ": motors: " + e.what());
        }
      }()) {
  const int n_motors = transmission_.num_motors();
  const int n_joints = layout.num_joints();
  const Fail fail = [&](const std::string& what) { throw SimError(layout.scene_file + ": motors: " + what); };
  for (int k = 0; k < n_motors; ++k) {
    motors_.push_back(parameters.motors[transmission_.motor_parameters_index()[k]]);
    motor_names_.push_back(motors_.back().name);
  }
  joint_qpos_ = layout.joint_qpos_adr;
  joint_dof_ = layout.joint_dof_adr;
  for (int k = 0; k < n_motors; ++k) actuator_.push_back(BindMotorTendon(m, layout, k, fail));
  AddReflectedRotorInertia(m, layout, fail);
  duty_ = voltage_ = back_emf_ = current_ = current_start_ = current_mean_ = shaft_torque_ =
      Eigen::VectorXd::Zero(n_motors);
  shaft_angle_ = shaft_speed_ = Eigen::VectorXd::Zero(n_motors);
  q_ = dq_ = Eigen::VectorXd::Zero(n_joints);
}

// Motor k's tendon and the motor on it: G's coefficients checked, the plant's own friction set.
int MotorPlant::BindMotorTendon(mjModel* m, const RobotLayout& layout, int k, const Fail& fail) {
  const int n_joints = layout.num_joints();
  const Eigen::MatrixXd& G = transmission_.joint_to_motor();
  const std::string& name = motor_names_[k];
  const int tendon = mj_name2id(m, mjOBJ_TENDON, name.c_str());
  if (tendon < 0) fail("no <fixed name=\"" + name + "\"> tendon for motor '" + name + "' (regenerate the MJCF)");
  const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
  if (actuator < 0 || m->actuator_trntype[actuator] != mjTRN_TENDON || m->actuator_trnid[2 * actuator] != tendon)
    fail("no <motor name=\"" + name + "\" tendon=\"" + name + "\"> actuator");
  // the actuator must pass the shaft torque through unchanged: a plain motor, gear 1, no limits
  if (m->actuator_gear[6 * actuator] != 1 || m->actuator_gainprm[mjNGAIN * actuator] != 1 ||
      m->actuator_biasprm[mjNBIAS * actuator] != 0 || m->actuator_biasprm[mjNBIAS * actuator + 1] != 0 ||
      m->actuator_biasprm[mjNBIAS * actuator + 2] != 0 || m->actuator_ctrllimited[actuator] ||
      m->actuator_forcelimited[actuator] || m->actuator_dyntype[actuator] != mjDYN_NONE)
    fail("motor '" + name + "': expected a plain <motor> with gear 1 and no control or force limits");
  Eigen::VectorXd coefficients = Eigen::VectorXd::Zero(n_joints);
  for (int w = m->tendon_adr[tendon]; w < m->tendon_adr[tendon] + m->tendon_num[tendon]; ++w) {
    if (m->wrap_type[w] != mjWRAP_JOINT) fail("tendon '" + name + "': expected a fixed tendon of joints");
    int k_joint = -1;
    for (int j = 0; j < n_joints; ++j)
      if (layout.joint_id[j] == m->wrap_objid[w]) k_joint = j;
    if (k_joint < 0) fail("tendon '" + name + "' spans a joint that is not the robot's");
    coefficients(k_joint) = m->wrap_prm[w];
  }
  if ((coefficients.transpose() - G.row(k)).cwiseAbs().maxCoeff() > 1e-9 * (1 + G.row(k).cwiseAbs().maxCoeff()))
    fail("tendon '" + name + "': its coefficients are not the robot configuration's G row (regenerate the MJCF)");
  // the plant's own friction
  m->tendon_damping[tendon] = motors_[k].viscous_friction;
  m->tendon_frictionloss[tendon] = motors_[k].static_friction;
  return actuator;
}

// Reflected rotor inertia: the diagonal as armature, the off-diagonal into qM each step.
void MotorPlant::AddReflectedRotorInertia(mjModel* m, const RobotLayout& layout, const Fail& fail) {
  const int n_motors = transmission_.num_motors();
  const int n_joints = layout.num_joints();
  Eigen::VectorXd rotor_inertia(n_motors);
  for (int k = 0; k < n_motors; ++k) rotor_inertia(k) = motors_[k].rotor_inertia;
  const Eigen::MatrixXd I_r = transmission_.ReflectedDiagonal(rotor_inertia);
  for (int a = 0; a < n_joints; ++a) {
    m->dof_armature[joint_dof_[a]] = I_r(a, a);
    for (int b = 0; b < n_joints; ++b) {
      if (a == b || I_r(a, b) == 0) continue;
      // qM stores, for dof i, the diagonal at dof_Madr[i] and then i's ancestors in order.
      const int i = std::max(joint_dof_[a], joint_dof_[b]), ancestor = std::min(joint_dof_[a], joint_dof_[b]);
      if (joint_dof_[a] != i) continue;  // each pair once, from the descendant
      int address = m->dof_Madr[i] + 1;
      int j = m->dof_parentid[i];
      while (j >= 0 && j != ancestor) {
        ++address;
        j = m->dof_parentid[j];
      }
      if (j != ancestor)
        fail("joints '" + layout.joint_names[a] + "' and '" + layout.joint_names[b] +
             "' are coupled but not on one kinematic chain");
      // MuJoCo's factorisation skips "simple" dofs, which would ignore the added entry
      if (m->dof_simplenum[i] > 0 || m->dof_simplenum[ancestor] > 0)
        fail("joints '" + layout.joint_names[a] + "' and '" + layout.joint_names[b] +
             "' are coupled but MuJoCo treats one as a simple dof");
      off_diagonal_.push_back({address, I_r(a, b)});
    }
  }
}

void MotorPlant::Reset() {
  duty_.setZero();
  voltage_.setZero();
  back_emf_.setZero();
  current_.setZero();
  current_start_.setZero();
  current_mean_.setZero();
  shaft_torque_.setZero();
}

void MotorPlant::SetDuty(const Eigen::VectorXd& duty) {
  if (duty.size() != num_motors())
    throw SimError("motor duty command: expected " + std::to_string(num_motors()) + " values, got " +
                   std::to_string(duty.size()));
  for (int k = 0; k < num_motors(); ++k)
    if (!std::isfinite(duty(k)))
      throw SimError("motor duty command: motor '" + motor_names_[k] + "': expected a finite number");
  duty_ = duty;
}

void MotorPlant::AddCoupledRotorInertia(const mjModel* m, mjData* d) const {
  if (off_diagonal_.empty()) return;
  for (const OffDiagonal& o : off_diagonal_) d->qM[o.address] += o.value;
  mj_factorM(m, d);
  mj_projectConstraint(m, d);
}

void MotorPlant::Actuate(mjData* d, const mjtNum* qpos, const mjtNum* qvel, double dt) {
  for (size_t j = 0; j < joint_qpos_.size(); ++j) {
    q_(j) = qpos[joint_qpos_[j]];
    dq_(j) = qvel[joint_dof_[j]];
  }
  // eq. 5.8/5.9: shaft angles and speeds from the joints'
  transmission_.MotorAnglesFromJointAngles(q_, shaft_angle_);
  transmission_.MotorAnglesFromJointAngles(dq_, shaft_speed_);
  for (int k = 0; k < num_motors(); ++k) {
    const actuation::BrushlessMotorParameters& motor = motors_[k];
    voltage_(k) = actuation::MotorVoltageFromDuty(motor, duty_(k));
    back_emf_(k) = motor.back_emf_constant * shaft_speed_(k);
    // eq. 5.2 over the step, exactly; eq. 5.3
    const actuation::MotorCurrentStep step =
        actuation::StepMotorCurrent(motor, voltage_(k), shaft_speed_(k), current_(k), dt);
    current_start_(k) = current_(k);
    current_mean_(k) = step.current_mean;
    current_(k) = step.current_end;
    shaft_torque_(k) = motor.torque_constant * step.current_mean;
    d->ctrl[actuator_[k]] = shaft_torque_(k);
  }
}

}  // namespace forcesim::sim
