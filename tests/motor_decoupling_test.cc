// The decoupled motor input (thesis eq. 5.25) against the plant: with the exact nominal model
// (plant = nominal, no inductance, no static friction, the links' inertia and the load torque
// included) the joints accelerate as y (eq. 5.24) through every coupling, at any pose and speed;
// without the back-EMF compensation, or with the links' inertia neglected as on the robot, they do
// not.
#include "controllers/motor_decoupling.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/simulator.h"
#include "tests/support/icub.h"
#include "tests/support/random_state.h"

namespace forcesim::controllers {
namespace {

sim::ActuationParameters Frictionless() {
  sim::ActuationParameters a = test_support::Icub().actuation;
  for (auto& m : a.motors) m.inductance = m.static_friction = 0;
  return a;
}

// One tick from a random moving state with the decoupled duty for y; returns max |ddq - y| and
// max |y|.
std::pair<double, double> StepWithDecoupledDuty(const DecouplingOptions& options, std::mt19937_64& rng) {
  sim::Simulator sim(std::string(FORCESIM_MODELS_DIR) + "/icub_mjcf/icub.xml");
  sim.mutable_model()->opt.gravity[2] = 0;
  const sim::ActuationParameters plant = Frictionless();
  sim.UseMotors(plant);
  const RobotDescription urdf = LoadRobotDescription(test_support::IcubUrdf());
  const sim::RobotLayout& layout = sim.layout();
  MotorDecoupling decoupling(plant, layout.joint_names, options, &urdf);
  test_support::SetRandomState(sim, rng, 0.5);
  mj_forward(sim.model(), sim.mutable_data());
  const int n = layout.num_joints();
  Eigen::VectorXd q(n), dq(n), bias(n), y(n), shaft_speed(sim.motors().num_motors()), duty;
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < n; ++k) {
    q(k) = sim.data()->qpos[layout.joint_qpos_adr[k]];
    dq(k) = sim.data()->qvel[layout.joint_dof_adr[k]];
    bias(k) = sim.data()->qfrc_bias[layout.joint_dof_adr[k]];  // Coriolis and centrifugal (gravity off)
    y(k) = u(rng);
  }
  decoupling.transmission().MotorAnglesFromJointAngles(dq, shaft_speed);  // theta_m' = G q'
  decoupling.Compute(y, q, shaft_speed, bias, duty);
  EXPECT_LT(duty.cwiseAbs().maxCoeff(), 800) << "within the board's full scale";
  sim.SetMotorDutyCommand(duty);
  sim.Tick();
  return {(sim.truth().ddq - y).cwiseAbs().maxCoeff(), y.cwiseAbs().maxCoeff()};
}

TEST(MotorDecoupling, TheJointsAccelerateAsCommandedThroughEveryCoupling) {
  std::mt19937_64 rng(21);
  DecouplingOptions exact;
  exact.reflected_link_inertia = true;
  exact.load_torque = true;
  for (int trial = 0; trial < 5; ++trial) {
    const auto [error, scale] = StepWithDecoupledDuty(exact, rng);
    EXPECT_LT(error, 1e-6 * scale) << "trial " << trial;
  }
  // negative controls: no back-EMF compensation; the links' inertia neglected (Sect. 5.2.5)
  DecouplingOptions no_back_emf = exact;
  no_back_emf.back_emf_compensation = 0;
  EXPECT_GT(StepWithDecoupledDuty(no_back_emf, rng).first, 0.1);
  DecouplingOptions as_the_robot = exact;
  as_the_robot.reflected_link_inertia = false;
  const auto [error, scale] = StepWithDecoupledDuty(as_the_robot, rng);
  EXPECT_GT(error, 1e-2 * scale);  // the torso and hips carry links heavier than their rotors
}

}  // namespace
}  // namespace forcesim::controllers
