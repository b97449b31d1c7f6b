// The position law through the decoupled motor input (thesis Sect. 5.2.1) in the closed loop,
// against its closed-form error dynamics e'' + kd e' + kp e = 0 (eq. 5.27): a step on the elbow
// (one motor) and on the shoulder roll (three coupled motors), gravity off, plant = nominal model
// without inductance or static friction, the links' inertia in the decoupling. Then the integral
// of eq. 5.29 against the steady error an unmodelled load (gravity) leaves, with a negative control.
#include "controllers/position_law.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/config/scenario.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios {
namespace {

config::Scenario StepScenario(const std::string& scene, const std::string& joint, double target,
                              const std::string& extra) {
  return config::LoadScenarioText("name: step\nscene: " + scene + R"(
duration: 1.0
estimator: {enabled: false}
actuation: motors
controllers:
  - {law: position, groups: all, gains: {kp: 100, kd: 20, derivative_samples: 1}}
trajectory:
  - {joint: )" + joint + ", type: waypoints, points: [[0.0, " +
                                      std::to_string(target) + "]]}\n" + extra,
                                  "<test>", "");
}

// max |q(t) - (q_d - e(t))| over the run for a critically damped e(t) = e0 (1 + 10 t) e^(-10 t)
// (kp = 100, kd = 20), and the largest motion of the other joints of `others`.
std::pair<double, double> StepError(session::Session& session, const std::string& joint, double target,
                                    const std::vector<std::string>& others) {
  const sim::RobotLayout& layout = session.layout();
  const int j = layout.FindJoint(joint);
  const double q0 = session.simulator().home_joint_positions()(j), e0 = target - q0;
  double worst = 0, others_moved = 0;
  while (!session.finished()) {
    session.Step();
    const double t = session.truth().time;
    const double e = e0 * (1 + 10 * t) * std::exp(-10 * t);
    worst = std::max(worst, std::abs(session.truth().q(j) - (target - e)));
    for (const auto& o : others) {
      const int k = layout.FindJoint(o);
      others_moved =
          std::max(others_moved, std::abs(session.truth().q(k) - session.simulator().home_joint_positions()(k)));
    }
  }
  return {worst, others_moved};
}

const std::string kZeroGravity = std::string(FORCESIM_TEST_DATA_DIR) + "/icub_zero_gravity.xml";
const std::string kExactPlant =
    "plant: {inductance: 0, static_friction: 0}\n"
    "decoupling: {back_emf_compensation: 1, reflected_link_inertia: true, shaft_speed_samples: 1}\n";

TEST(PositionLaw, StepResponseIsTheClosedFormOfEq527) {
  for (const auto& [joint, target] :
       std::vector<std::pair<std::string, double>>{{"l_elbow", 0.9}, {"l_shoulder_roll", 0.5}}) {
    session::Session session(StepScenario(kZeroGravity, joint, target, kExactPlant));
    const auto [worst, others] = StepError(session, joint, target, {"l_shoulder_pitch", "l_shoulder_yaw"});
    // 2 % of the 0.1 rad step: what the loop's one-sample delay and the backward-difference
    // derivative (together about 1.5 ms at a 10 rad/s bandwidth) leave
    EXPECT_LT(worst, 0.002) << joint;
    // decoupled: a pure shoulder-roll (or elbow) step leaves pitch and yaw within 0.5 % of the
    // step; what moves them is the roll's Coriolis and centrifugal torques, which the decoupling
    // leaves out (no load term)
    EXPECT_LT(others, 5e-4) << joint;
  }
}

TEST(PositionLaw, OnTheRealPlantTheStepStopsWithinTheStaticFrictionBand) {
  // The decoupling as the robot ran it (links' inertia neglected), the plant with its inductance
  // and static friction: the roll stops where the law's restoring torque, I_r kp e with I_r the
  // roll's reflected rotor inertia, meets the friction its two motors reflect, sum_k |G_k| f_k.
  session::Session session(
      StepScenario(kZeroGravity, "l_shoulder_roll", 0.5, "decoupling: {back_emf_compensation: 1}\n"));
  const auto [worst, others] = StepError(session, "l_shoulder_roll", 0.5, {"l_shoulder_pitch", "l_shoulder_yaw"});
  const actuation::Transmission& t = session.simulator().motors().transmission();
  const int roll = session.layout().FindJoint("l_shoulder_roll");
  double friction = 0, rotor = 0;
  for (int k = 0; k < t.num_motors(); ++k) {
    const actuation::BrushlessMotorParameters& m = session.simulator().motors().motors()[k];
    friction += std::abs(t.joint_to_motor()(k, roll)) * m.static_friction;
    rotor += m.rotor_inertia * t.joint_to_motor()(k, roll) * t.joint_to_motor()(k, roll);
  }
  const double band = friction / (rotor * 100);
  const double final_error = std::abs(session.truth().q(roll) - 0.5);
  EXPECT_LT(final_error, 1.1 * band) << "band " << band;
  EXPECT_GT(final_error, 0.2 * band) << "the friction must show";
  EXPECT_GT(worst, 0.002);  // no longer the ideal second-order response
}

TEST(PositionLaw, CoulombCompensationShrinksTheStaticFrictionBand) {
  // The same step with Coulomb compensation (the nominal static friction, in the direction of the
  // commanded torque at rest, or the firmware's: in the direction of the speed above a threshold):
  // the roll stops much closer to its target. With iCubGenova01's measured friction (1.8 N m at
  // the roll, models/icub/robot.yaml) the joint still moves when the firmware's compensation acts,
  // so both bring it to about two encoder ticks (measured 0.0025 and 0.0027 rad against 0.013).
  auto final_error = [](const std::string& decoupling) {
    session::Session session(StepScenario(kZeroGravity, "l_shoulder_roll", 0.5, decoupling));
    while (!session.finished()) session.Step();
    return std::abs(session.truth().q(session.layout().FindJoint("l_shoulder_roll")) - 0.5);
  };
  const double without = final_error("decoupling: {back_emf_compensation: 1}\n");
  const double with =
      final_error("decoupling: {back_emf_compensation: 1, coulomb_compensation: 1, coulomb_at_rest: true}\n");
  const double firmware = final_error("decoupling: {back_emf_compensation: 1, coulomb_compensation: 1}\n");
  const double tick = 2 * M_PI / 4096;  // the joint encoders' quantum
  EXPECT_GT(without, 5 * tick);
  EXPECT_LT(with, 0.3 * without);
  EXPECT_LT(firmware, 0.3 * without);
  EXPECT_LT(std::max(with, firmware), 2.5 * tick);
}

TEST(PositionLaw, TheIntegralRemovesTheErrorGravityLeaves) {
  // gravity on, not in the model (no load term): the PD keeps a steady error; eq. 5.29 removes it
  auto steady_error = [](const std::string& gains) {
    session::Session session(config::LoadScenarioText(R"(name: hold
scene: icub_mjcf/scene.xml
duration: 3.0
estimator: {enabled: false}
plant: {inductance: 0, static_friction: 0}
decoupling: {reflected_link_inertia: true}
controllers:
  - {law: position, groups: all, gains: )" + gains + "}\n",
                                                      "<test>", ""));
    while (!session.finished()) session.Step();
    const int j = session.layout().FindJoint("l_shoulder_pitch");
    return std::abs(session.truth().q(j) - session.simulator().home_joint_positions()(j));
  };
  const double without = steady_error("{kp: 100, kd: 20}");
  const double with = steady_error("{kp: 100, kd: 20, ki: 300, integral_limit: 1}");
  EXPECT_GT(without, 5e-3);         // gravity / (kp I): a few mrad
  EXPECT_LT(with, 0.05 * without);  // the integral removes it
}

// A held posture on the thesis' hardware: 4096-tick joint encoders (the position loop's feedback)
// and 48-tick motor halls (the back-EMF compensation's speed), the motors with their static
// friction, gravity on. The position loop with its integral (eq. 5.29) and the boards' derivative
// (mean of the last 10 differences) holds every joint within a few encoder ticks and does not
// chatter: the noise-free F/T force varies by less than half the sensor's own noise (sigma 0.3 N).
// The negative control: the same loop with a one-sample derivative turns each encoder tick into a
// kd x 1.5 rad/s kick and shakes the arms by about 1 N (13 N peak to peak). Gains: no source for
// the boards' position gains; these are chosen (the defaults, kp 100 without an integral, leave
// the torso 8 degrees below its reference).
struct Hold {
  double worst_error_ticks = 0, worst_motion_ticks = 0;
  double worst_ft_force_sigma = 0;  // [N], noise-free F/T force, any sensor and axis
};
Hold HoldPosture(int derivative_samples) {
  session::Session session(config::LoadScenarioText(R"(name: hold
scene: icub_mjcf/scene.xml
duration: 5.0
noise: icub_2010
estimator: {enabled: false}
controllers:
  - {law: position, groups: all, gains: {kp: 400, kd: 40, ki: 2000, integral_limit: 1, derivative_samples: )" +
                                                        std::to_string(derivative_samples) + "}}\n",
                                                    "<test>", ""));
  const double ticks_per_rad = 4096 / (2 * M_PI);
  const int n = session.layout().num_joints();
  Eigen::VectorXd q_min = Eigen::VectorXd::Constant(n, 1e9), q_max = -q_min;
  double worst_error = 0;
  const int n_ft = static_cast<int>(session.truth().ft.size());
  std::vector<Eigen::Vector3d> sum(n_ft, Eigen::Vector3d::Zero()), sum_squares(n_ft, Eigen::Vector3d::Zero());
  long samples = 0;
  while (!session.finished()) {
    session.Step();
    if (session.truth().time < 3.0) continue;  // settled: the integral has taken up gravity
    const Eigen::VectorXd& q = session.truth().q;
    q_min = q_min.cwiseMin(q);
    q_max = q_max.cwiseMax(q);
    worst_error =
        std::max(worst_error, (q - session.controller_input().joint_position_reference).cwiseAbs().maxCoeff());
    for (int i = 0; i < n_ft; ++i) {
      sum[i] += session.truth().ft[i].force;
      sum_squares[i] += session.truth().ft[i].force.cwiseAbs2();
    }
    ++samples;
  }
  Hold hold;
  hold.worst_error_ticks = worst_error * ticks_per_rad;
  hold.worst_motion_ticks = (q_max - q_min).maxCoeff() * ticks_per_rad;
  for (int i = 0; i < n_ft; ++i) {
    const Eigen::Vector3d mean = sum[i] / samples;
    const Eigen::Vector3d variance = sum_squares[i] / samples - mean.cwiseAbs2();
    hold.worst_ft_force_sigma = std::max(hold.worst_ft_force_sigma, variance.cwiseMax(0).cwiseSqrt().maxCoeff());
  }
  return hold;
}

TEST(PositionLaw, AHeldPostureOnTheThesisHardwareStaysWithinAFewEncoderTicks) {
  const Hold boards = HoldPosture(10);
  EXPECT_LT(boards.worst_error_ticks, 4.0);      // within 4 ticks of the reference (measured 2.5)
  EXPECT_LT(boards.worst_motion_ticks, 5.0);     // moving by at most 5 (measured 3.5)
  EXPECT_LT(boards.worst_ft_force_sigma, 0.4);   // measured 0.26 N (0.08 N with the datasheet friction)
  EXPECT_GT(boards.worst_ft_force_sigma, 1e-4);  // the quantised loop does move the limbs a little
  const Hold one_sample = HoldPosture(1);
  EXPECT_GT(one_sample.worst_ft_force_sigma, 0.5);  // chatter (measured 1.0 N)
}

}  // namespace
}  // namespace forcesim::scenarios
