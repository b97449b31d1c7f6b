// The motors in the loop against independent computations: joint accelerations of a known motor
// torque through the coupled rotor inertia (eq. 5.18) against MuJoCo's own mass matrix plus the
// rotors' inertia built from the tendons' Jacobian; the back-EMF damping felt at a joint
// (k_t k_omega N^2 / R, Fig. 5.1) by hand; stall torque through the whole plant.
#include "sim/motor_plant.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "sim/simulator.h"
#include "tests/support/icub.h"

namespace forcesim::sim {
namespace {

const std::string kScene = std::string(FORCESIM_MODELS_DIR) + "/icub_mjcf/icub.xml";

// The iCub plant without inductance (the current is V/R at once) and without static friction.
actuation::ActuationParameters Frictionless() {
  actuation::ActuationParameters a = test_support::Icub().actuation;
  for (auto& m : a.motors) {
    m.inductance = 0;
    m.static_friction = 0;
  }
  return a;
}

TEST(MotorPlant, KnownMotorTorquesGiveTheAccelerationsOfTheReflectedInertia) {
  Simulator sim(kScene);
  sim.mutable_model()->opt.gravity[2] = 0;
  sim.UseMotors(Frictionless());
  sim.Reset("home");
  const MotorPlant& plant = sim.motors();
  const int n_m = plant.num_motors();
  // Duty per motor; at rest and with L = 0 each shaft torque is k_t V / R exactly.
  Eigen::VectorXd duty(n_m);
  for (int k = 0; k < n_m; ++k) duty(k) = 40.0 * std::sin(1.0 + k);
  sim.SetMotorDutyCommand(duty);
  sim.Tick();
  Eigen::VectorXd tau_m(n_m);
  for (int k = 0; k < n_m; ++k) {
    const actuation::BrushlessMotorParameters& p = plant.motors()[k];
    tau_m(k) = p.torque_constant * (duty(k) / p.duty_per_volt) / p.resistance;
    EXPECT_NEAR(sim.truth().motors.shaft_torque(k), tau_m(k), 1e-12);
  }

  // Independently: MuJoCo's mass matrix at the same state without armature, plus
  // sum_k I_m,k J_k^T J_k from the tendons' Jacobians J_k (= rows of G), then M qacc = J^T tau_m.
  const mjModel* m = sim.model();
  mjData* d = mj_makeData(m);
  mjModel* bare = mj_copyModel(nullptr, m);
  for (int i = 0; i < bare->nv; ++i) bare->dof_armature[i] = 0;
  bare->opt.jacobian = mjJAC_DENSE;  // ten_J as a dense ntendon x nv matrix
  mj_resetDataKeyframe(bare, d, mj_name2id(bare, mjOBJ_KEY, "home"));
  mj_forward(bare, d);
  Eigen::MatrixXd M_links(m->nv, m->nv);
  mj_fullM(bare, M_links.data(), d->qM);  // symmetric: row/column order does not matter
  Eigen::MatrixXd M_rotors = Eigen::MatrixXd::Zero(m->nv, m->nv);
  Eigen::MatrixXd J =
      Eigen::Map<Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(d->ten_J, m->ntendon, m->nv);
  Eigen::VectorXd generalized = Eigen::VectorXd::Zero(m->nv);
  for (int k = 0; k < n_m; ++k) {
    const int t = mj_name2id(m, mjOBJ_TENDON, plant.motor_names()[k].c_str());
    M_rotors += plant.motors()[k].rotor_inertia * J.row(t).transpose() * J.row(t);
    generalized += J.row(t).transpose() * tau_m(k);
  }
  const Eigen::VectorXd qacc = (M_links + M_rotors).ldlt().solve(generalized);
  const RobotLayout& layout = sim.layout();
  double worst = 0, scale = 0;
  for (int j = 0; j < layout.num_joints(); ++j) {
    worst = std::max(worst, std::abs(sim.truth().ddq(j) - qacc(layout.joint_dof_adr[j])));
    scale = std::max(scale, std::abs(qacc(layout.joint_dof_adr[j])));
  }
  EXPECT_LT(worst, 1e-6 * scale) << "worst " << worst << " of " << scale;
  // negative control: the rotors as a diagonal armature only (no coupling) move the joints differently
  const Eigen::MatrixXd diagonal_only = M_links + Eigen::MatrixXd(M_rotors.diagonal().asDiagonal());
  const Eigen::VectorXd qacc_diagonal = diagonal_only.ldlt().solve(generalized);
  EXPECT_GT((qacc_diagonal - qacc).cwiseAbs().maxCoeff(), 1e-2 * scale);
  mj_deleteData(d);
  mj_deleteModel(bare);
}

TEST(MotorPlant, ShortCircuitedMotorsDampTheJointsByTheirBackEmf) {
  Simulator sim(kScene);
  sim.mutable_model()->opt.gravity[2] = 0;
  const actuation::ActuationParameters plant_parameters = Frictionless();
  sim.UseMotors(plant_parameters);
  sim.Reset("home");
  const RobotLayout& layout = sim.layout();
  const int elbow = layout.FindJoint("l_elbow"), pitch = layout.FindJoint("l_shoulder_pitch");
  sim.mutable_data()->qvel[layout.joint_dof_adr[elbow]] = 0.5;
  sim.mutable_data()->qvel[layout.joint_dof_adr[pitch]] = 0.2;
  sim.SetMotorDutyCommand(Eigen::VectorXd::Zero(sim.motors().num_motors()));  // V = 0
  sim.Tick();
  Eigen::VectorXd tau_j(layout.num_joints());
  sim.motors().transmission().JointTorquesFromMotorTorques(sim.truth().motors.shaft_torque, tau_j);
  // elbow: one RBE-01210 through 100:1, -N^2 k_t k_omega / R dq (Table 5.1 M2/M3 values)
  EXPECT_NEAR(tau_j(elbow), -100.0 * 100.0 * 0.0236 * 0.0236 / 0.698 * 0.5, 1e-9);
  // shoulder pitch moves motors 1, 2, 3 by N [1, -r, -r] dq (eq. 5.43, r = 65/40): the damping it
  // feels is N^2 (k1 + r^2 k2 + r^2 k3), k = k_t k_omega / R: 25.3 (motor 1 alone) + 2 x 21.1
  const double r = 65.0 / 40.0, k1 = 0.0410 * 0.0410 / 0.664, k23 = 0.0236 * 0.0236 / 0.698;
  EXPECT_NEAR(tau_j(pitch), -100.0 * 100.0 * (k1 + 2 * r * r * k23) * 0.2, 1e-9);
  EXPECT_NEAR(100.0 * 100.0 * k1, 25.3, 0.05);  // the thesis-era shoulder motor's 25 N m s/rad
}

// With no joint damping left (the motors' friction is on their tendons, explicit), Euler moves
// the state with the truth's acceleration: (dq(t+h) - dq(t)) / h = ddq(t), with the motors'
// static friction, gravity and joint motion all acting.
TEST(MotorPlant, TheTruthsAccelerationIsTheOneThatMovesTheState) {
  Simulator sim(kScene);
  sim.UseMotors(test_support::Icub().actuation);
  const int n_m = sim.motors().num_motors();
  double worst = 0;
  Eigen::VectorXd previous_dq, previous_ddq;
  for (int tick = 0; tick < 400; ++tick) {
    Eigen::VectorXd duty(n_m);
    for (int k = 0; k < n_m; ++k) duty(k) = 150 * std::sin(0.02 * tick + k);
    sim.SetMotorDutyCommand(duty);
    sim.Tick();
    if (tick > 0) {
      const Eigen::VectorXd fd = (sim.truth().dq - previous_dq) / sim.timestep();
      worst = std::max(worst, (fd - previous_ddq).cwiseAbs().maxCoeff());
    }
    previous_dq = sim.truth().dq;
    previous_ddq = sim.truth().ddq;
  }
  EXPECT_LT(worst, 1e-9) << "rad/s^2";
  EXPECT_GT(previous_dq.cwiseAbs().maxCoeff(), 0.05);  // the joints did move
}

// The hall encoders read the shaft angle in steps of 2 pi / 48 (thesis Sect. 5.3): within half a
// tick of the truth, on the tick grid, and 100 times finer at the joint of a 100:1 motor.
TEST(MotorPlant, HallEncodersQuantiseTheShaftAngle) {
  Simulator sim(kScene, SensorNoiseSettings::Realistic());
  sim.UseMotors(test_support::Icub().actuation);
  const int n_m = sim.motors().num_motors();
  const double tick = 2 * M_PI / 48;
  int moved = 0;
  for (int t = 0; t < 200; ++t) {
    sim.SetMotorDutyCommand(Eigen::VectorXd::Constant(n_m, 60.0));
    sim.Tick();
    for (int k = 0; k < n_m; ++k) {
      const double measured = sim.sensors().motor_positions(k), truth = sim.truth().motors.shaft_angle(k);
      EXPECT_LE(std::abs(measured - truth), tick / 2 + 1e-12);
      EXPECT_NEAR(std::remainder(measured, tick), 0, 1e-9);
      moved += t == 199 && std::abs(truth) > 2 * tick;
    }
  }
  EXPECT_GT(moved, 10);
  EXPECT_EQ(sim.sensors().motor_currents.size(), n_m);
  EXPECT_TRUE(sim.sensors().motor_currents.isApprox(sim.truth().motors.current));
}

TEST(MotorPlant, BadMotorCommandsAndScenesAreNamedErrors) {
  Simulator sim(kScene);
  EXPECT_THROW(sim.SetMotorDutyCommand(Eigen::VectorXd::Zero(32)), SimError);  // ideal joint torques
  sim.UseMotors(test_support::Icub().actuation);
  EXPECT_THROW(sim.SetJointTorqueCommand(Eigen::VectorXd::Zero(32)), SimError);
  try {
    sim.SetMotorDutyCommand(Eigen::VectorXd::Zero(3));
    ADD_FAILURE();
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 32 values, got 3"), std::string::npos) << e.what();
  }
  actuation::ActuationParameters renamed = test_support::Icub().actuation;
  renamed.motors[0].name = "ghost_motor";
  renamed.transmissions[0].motors[0] = "ghost_motor";
  Simulator other(kScene);
  try {
    other.UseMotors(renamed);
    ADD_FAILURE();
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("no <fixed name=\"ghost_motor\"> tendon"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forcesim::sim
