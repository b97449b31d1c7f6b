// The position law through the decoupled motor input (thesis Sect. 5.2.1) in the closed loop,
// against its closed-form error dynamics e'' + kd e' + kp e = 0 (eq. 5.27): a step on the elbow
// (one motor) and on the shoulder roll (three coupled motors), gravity off, plant = nominal model
// without inductance or static friction, the links' inertia in the decoupling. Then the integral
// of eq. 5.29 against the steady error an unmodelled load (gravity) leaves, with a negative control.
#include "controllers/position_law.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/scenario.h"
#include "scenarios/session.h"

namespace forcesim::scenarios {
namespace {

Scenario StepScenario(const std::string& scene, const std::string& joint, double target, const std::string& extra) {
  return LoadScenarioText("name: step\nscene: " + scene + R"(
duration: 1.0
estimator: {enabled: false}
actuation: motors
controllers:
  - {law: position, groups: all, gains: {kp: 100, kd: 20, derivative_samples: 1}}
trajectory:
  - {joint: )" + joint + ", type: waypoints, points: [[0.0, " + std::to_string(target) + "]]}\n" + extra,
                          "<test>", "");
}

// max |q(t) - (q_d - e(t))| over the run for a critically damped e(t) = e0 (1 + 10 t) e^(-10 t)
// (kp = 100, kd = 20), and the largest motion of the other joints of `others`.
std::pair<double, double> StepError(Session& session, const std::string& joint, double target,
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
      others_moved = std::max(others_moved, std::abs(session.truth().q(k) - session.simulator().home_joint_positions()(k)));
    }
  }
  return {worst, others_moved};
}

const std::string kZeroGravity = std::string(FORCESIM_TEST_DATA_DIR) + "/icub_zero_gravity.xml";
const std::string kExactPlant =
    "plant: {inductance: 0, static_friction: 0}\n"
    "decoupling: {back_emf_compensation: 1, reflected_link_inertia: true, shaft_speed_samples: 1}\n";

TEST(PositionLaw, StepResponseIsTheClosedFormOfEq527) {
  for (const auto& [joint, target] : std::vector<std::pair<std::string, double>>{{"l_elbow", 0.9}, {"l_shoulder_roll", 0.5}}) {
    Session session(StepScenario(kZeroGravity, joint, target, kExactPlant));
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
  Session session(StepScenario(kZeroGravity, "l_shoulder_roll", 0.5, "decoupling: {back_emf_compensation: 1}\n"));
  const auto [worst, others] = StepError(session, "l_shoulder_roll", 0.5, {"l_shoulder_pitch", "l_shoulder_yaw"});
  const sim::Transmission& t = session.simulator().motors().transmission();
  const int roll = session.layout().FindJoint("l_shoulder_roll");
  double friction = 0, rotor = 0;
  for (int k = 0; k < t.num_motors(); ++k) {
    const sim::BrushlessMotorParameters& m = session.simulator().motors().motors()[k];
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
  // commanded torque at rest): the roll stops much closer to its target.
  auto final_error = [](const std::string& decoupling) {
    Session session(StepScenario(kZeroGravity, "l_shoulder_roll", 0.5, decoupling));
    while (!session.finished()) session.Step();
    return std::abs(session.truth().q(session.layout().FindJoint("l_shoulder_roll")) - 0.5);
  };
  const double without = final_error("decoupling: {back_emf_compensation: 1}\n");
  const double with = final_error("decoupling: {back_emf_compensation: 1, coulomb_compensation: 1, coulomb_at_rest: true}\n");
  // the firmware's own (the sign of the speed above a threshold, nothing below) cannot free a
  // joint that friction has stopped
  const double firmware = final_error("decoupling: {back_emf_compensation: 1, coulomb_compensation: 1}\n");
  EXPECT_GT(firmware, 0.5 * without);
  EXPECT_GT(without, 1e-3);
  EXPECT_LT(with, 0.1 * without);
}

TEST(PositionLaw, TheIntegralRemovesTheErrorGravityLeaves) {
  // gravity on, not in the model (no load term): the PD keeps a steady error; eq. 5.29 removes it
  auto steady_error = [](const std::string& gains) {
    Session session(LoadScenarioText(R"(name: hold
scene: icub_mjcf/scene.xml
duration: 3.0
estimator: {enabled: false}
plant: {inductance: 0, static_friction: 0}
decoupling: {reflected_link_inertia: true}
controllers:
  - {law: position, groups: all, gains: )" + gains + "}\n", "<test>", ""));
    while (!session.finished()) session.Step();
    const int j = session.layout().FindJoint("l_shoulder_pitch");
    return std::abs(session.truth().q(j) - session.simulator().home_joint_positions()(j));
  };
  const double without = steady_error("{kp: 100, kd: 20}");
  const double with = steady_error("{kp: 100, kd: 20, ki: 300, integral_limit: 1}");
  EXPECT_GT(without, 5e-3);        // gravity / (kp I): a few mrad
  EXPECT_LT(with, 0.05 * without);  // the integral removes it
}

}  // namespace
}  // namespace forcesim::scenarios
