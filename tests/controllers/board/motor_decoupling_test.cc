// The decoupled motor input (thesis eq. 5.25) against the plant: with the exact nominal model
// (plant = nominal, no inductance, no static friction, the links' inertia and the load torque
// included) the joints accelerate as y (eq. 5.24) through every coupling, at any pose and speed;
// without the back-EMF compensation, or with the links' inertia neglected as on the robot, they do
// not.
#include "controllers/board/motor_decoupling.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/simulator.h"
#include "tests/support/icub.h"
#include "tests/support/random_state.h"

namespace forcesim::board {
namespace {

actuation::ActuationParameters Frictionless() {
  actuation::ActuationParameters a = test_support::Icub().actuation;
  for (auto& m : a.motors) m.inductance = m.static_friction = 0;
  return a;
}

// One tick from a random moving state with the decoupled duty for y; returns max |ddq - y| and
// max |y|.
std::pair<double, double> StepWithDecoupledDuty(const DecouplingOptions& options, std::mt19937_64& rng) {
  sim::Simulator sim(std::string(FORCESIM_MODELS_DIR) + "/icub_mjcf/icub.xml");
  sim.mutable_model()->opt.gravity[2] = 0;
  const actuation::ActuationParameters plant = Frictionless();
  sim.UseMotors(plant);
  const estimator::RobotDescription urdf = estimator::LoadRobotDescription(test_support::IcubUrdf());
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

// The boards' options around the decoupling, against their closed forms on the nominal model:
// the first-order command filter (a step in y reaches 1 - (1 - alpha)^k of its unfiltered duty
// after k samples, alpha = dt / (dt + 1 / (2 pi f_c))), and the Coulomb compensation (the duty of
// the static friction torque, R tau_s / k_t h, in the direction of the speed when moving, in
// proportion to the command at rest).
TEST(MotorDecoupling, TheCommandFilterAndTheCoulombCompensationFollowTheirClosedForms) {
  const actuation::ActuationParameters nominal = test_support::Icub().actuation;
  const std::vector<std::string> joints = {"l_elbow"};
  actuation::ActuationParameters elbow_only = nominal;
  elbow_only.transmissions.clear();
  for (const auto& t : nominal.transmissions)
    if (t.joints == joints) elbow_only.transmissions.push_back(t);
  ASSERT_EQ(elbow_only.transmissions.size(), 1u);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(1), zero = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd y = Eigen::VectorXd::Constant(1, 2.0), duty, unfiltered;
  MotorDecoupling plain(elbow_only, joints, DecouplingOptions{});
  plain.Compute(y, q, zero, zero, unfiltered);

  DecouplingOptions filtered_options;
  filtered_options.command_filter_cutoff = 3;
  const double dt = 1e-3, alpha = dt / (dt + 1 / (2 * M_PI * 3));
  MotorDecoupling filtered(elbow_only, joints, filtered_options, nullptr, dt);
  filtered.Compute(zero, q, zero, zero, duty);  // starts at rest
  for (int k = 1; k <= 200; ++k) {
    filtered.Compute(y, q, zero, zero, duty);
    ASSERT_NEAR(duty(0), unfiltered(0) * (1 - std::pow(1 - alpha, k)), 1e-12 * std::abs(unfiltered(0))) << k;
  }
  EXPECT_NEAR(duty(0) / unfiltered(0), 1 - std::exp(-2 * M_PI * 3 * 0.2), 0.01);  // ~ the continuous filter

  const actuation::Transmission& t = plain.transmission();
  const actuation::BrushlessMotorParameters& m = nominal.motors[t.motor_parameters_index()[0]];
  const double friction_duty = m.duty_per_volt * m.resistance / m.torque_constant * m.static_friction;
  DecouplingOptions coulomb_options;
  coulomb_options.coulomb_compensation = 1;
  coulomb_options.back_emf_compensation = 0;
  MotorDecoupling firmware(elbow_only, joints, coulomb_options);  // nothing below coulomb_speed
  coulomb_options.coulomb_at_rest = true;
  MotorDecoupling coulomb(elbow_only, joints, coulomb_options);
  DecouplingOptions no_coulomb = coulomb_options;
  no_coulomb.coulomb_compensation = 0;
  MotorDecoupling reference(elbow_only, joints, no_coulomb);
  Eigen::VectorXd base;
  const Eigen::VectorXd fast = Eigen::VectorXd::Constant(1, -40.0);  // shaft speed [rad/s], above coulomb_speed
  reference.Compute(y, q, fast, zero, base);
  coulomb.Compute(y, q, fast, zero, duty);
  EXPECT_NEAR(duty(0) - base(0), -friction_duty, 1e-9);  // against the motion, not the command
  firmware.Compute(y, q, fast, zero, duty);
  EXPECT_NEAR(duty(0) - base(0), -friction_duty, 1e-9);
  reference.Compute(y, q, zero, zero, base);
  firmware.Compute(y, q, zero, zero, duty);
  EXPECT_EQ(duty(0), base(0));  // the firmware's deadband
  // at rest a small command gets its own size again (up to the friction), a large one the friction
  const double shaft_torque_per_y = m.rotor_inertia * t.joint_to_motor()(0, 0);
  for (double torque_fraction : {0.25, 3.0}) {
    const Eigen::VectorXd y_rest =
        Eigen::VectorXd::Constant(1, torque_fraction * m.static_friction / shaft_torque_per_y);
    reference.Compute(y_rest, q, zero, zero, base);
    coulomb.Compute(y_rest, q, zero, zero, duty);
    EXPECT_NEAR(duty(0) - base(0), std::min(torque_fraction, 1.0) * friction_duty, 1e-9 * friction_duty)
        << torque_fraction;
  }
}

}  // namespace
}  // namespace forcesim::board