// Impedance on the estimator's virtual torques through the decoupled motor input (thesis eq.
// 5.37) in the closed loop: a push on the hand deflects every arm joint by tau_ext / K_d (eq. 5.36)
// within 2 %, tau_ext from the simulator's truth. The decoupling carries the load term T_tau tau_j
// of eq. 5.44 with the estimator's virtual torques (which contain the links' inertia, so that term
// is left out): only then is theta'' = y with a load on the joints. Then the fallback: without virtual torques (no
// estimator, or torques older than the 200 ms watchdog) the law holds position and says so.
#include "controllers/impedance_law.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenarios/config/scenario.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios {
namespace {

const std::string kZeroGravity = std::string(FORCESIM_TEST_DATA_DIR) + "/icub_zero_gravity.xml";

// The left arm in impedance control (K_d 20 N m/rad, 5 at the wrist), gravity off, the plant equal
// to the nominal model but for the motors' inductance and friction, the hand pushed from 0.3 s on.
// extra_gains goes into the law's gains, law_extra below the law (e.g. a schedule).
config::Scenario PushedLeftArm(double duration, const std::string& decoupling, const std::string& extra_gains = "",
                               const std::string& law_extra = "") {
  return config::LoadScenarioText("name: pushed_left_arm\nscene: " + kZeroGravity +
                                      "\nduration: " + std::to_string(duration) +
                                      R"(
estimator: {derivatives: exact, kinematics: fixed_base}
plant: {inductance: 0, static_friction: 0}
decoupling: )" + decoupling + R"(
controllers:
  - law: impedance
    groups: left_arm
    gains: {stiffness: 20, damping: 4, inertia: 0.5, derivative_samples: 1)" +
                                      extra_gains + R"(}
    joint_gains: {l_elbow: {inertia: 0.2}, l_wrist: {inertia: 0.05, stiffness: 5, damping: 0.5}}
)" + law_extra + R"(  - {law: position, groups: [torso, head, right_arm, left_leg, right_leg]}
pushes:
  - {link: l_hand, point: [0.06, 0.0, -0.01], force: [0.0, 4.0, -6.0], start: 0.3, duration: 10}
)",
                                  "<test>", "");
}

// At rest the joint transmits -tau_ext (it holds the push): the deflection tau_ext / K_d predicted
// from the truth, and the actual one.
double PredictedDeflection(const session::Session& session, int j, double stiffness) {
  return -session.truth().joint_torque(j) / stiffness;
}
double ActualDeflection(const session::Session& session, int j) {
  return session.truth().q(j) - session.simulator().home_joint_positions()(j);
}

TEST(ImpedanceLaw, APushDeflectsEachJointByTheExternalTorqueOverTheStiffness) {
  session::Session session(PushedLeftArm(4.0, "{load_torque: true, shaft_speed_samples: 1}"));
  while (!session.finished()) session.Step();
  const sim::RobotLayout& layout = session.layout();
  const robot::RobotConfig::JointGroup& arm = *session.robot().FindJointGroup("left_arm");
  int checked = 0;
  for (const std::string& name : arm.joints) {
    const int j = layout.FindJoint(name);
    const double stiffness = name.rfind("l_wrist", 0) == 0 ? 5 : 20;
    const double predicted = PredictedDeflection(session, j, stiffness);
    const double deflection = ActualDeflection(session, j);
    EXPECT_NEAR(deflection, predicted, 0.02 * std::abs(predicted) + 2e-4) << name;
    EXPECT_EQ(session.command().joint_fallback(j), 0) << name;
    checked += std::abs(predicted) > 0.02;
  }
  EXPECT_GE(checked, 3);                                      // the push really loads several joints
  EXPECT_LT(session.truth().dq.cwiseAbs().maxCoeff(), 1e-3);  // at rest
}

// The decoupling without its load term (as the real robot ran, Sect. 5.2.5) is a plant/model
// mismatch: theta'' != y under a load, and the push deflects the joints by more than
// tau_ext / K_d. The integral of the torque error (eq. 5.38) restores the stiffness law; without
// it the error stays (the negative control).
struct Deflection {
  double worst_relative_error = 0;  // max over loaded joints of |deflection - tau_ext/K_d| / |tau_ext/K_d|
  double speed = 0;                 // largest joint speed at the end [rad/s]
};
Deflection PushedArmWithoutTheLoadTerm(double ki) {
  session::Session session(PushedLeftArm(8.0, "{load_torque: false, shaft_speed_samples: 1}",
                                         ", integral_limit: 100, ki: " + std::to_string(ki)));
  while (!session.finished()) session.Step();
  Deflection d;
  for (const std::string& name : session.robot().FindJointGroup("left_arm")->joints) {
    const int j = session.layout().FindJoint(name);
    const double stiffness = name.rfind("l_wrist", 0) == 0 ? 5 : 20;
    const double predicted = PredictedDeflection(session, j, stiffness);
    if (std::abs(predicted) < 0.02) continue;
    d.worst_relative_error =
        std::max(d.worst_relative_error, std::abs(ActualDeflection(session, j) - predicted) / std::abs(predicted));
  }
  d.speed = session.truth().dq.cwiseAbs().maxCoeff();
  return d;
}

TEST(ImpedanceLaw, TheTorqueIntegralRemovesTheErrorOfANeglectedLoadTerm) {
  const Deflection proportional = PushedArmWithoutTheLoadTerm(0);
  const Deflection integral = PushedArmWithoutTheLoadTerm(5);
  EXPECT_GT(proportional.worst_relative_error, 0.1);  // the mismatch shows
  EXPECT_LT(integral.worst_relative_error, 0.02);     // and the integral removes it
  EXPECT_LT(integral.speed, 1e-3);
}

// Stiffness changed during the run (the scenario's schedule, as iCub's high-level commands did,
// thesis Fig. 5.8): under the same push the deflection follows tau_ext / K_d before and after.
TEST(ImpedanceLaw, AScheduledStiffnessChangesTheDeflectionDuringTheRun) {
  session::Session session(
      PushedLeftArm(6.0, "{load_torque: true, shaft_speed_samples: 1}", "",
                    "    schedule:\n      - {time: 3.0, gains: {stiffness: 40, damping: 6}, joint_gains: "
                    "{l_wrist: {stiffness: 10, damping: 0.7}}}\n"));
  const sim::RobotLayout& layout = session.layout();
  const int elbow = layout.FindJoint("l_elbow"), wrist = layout.FindJoint("l_wrist_pitch");
  auto deflection_error = [&](int j, double stiffness) {
    const double predicted = PredictedDeflection(session, j, stiffness);
    return std::abs(ActualDeflection(session, j) - predicted) / std::abs(predicted);
  };
  while (session.truth().time < 2.999) session.Step();
  const long ticks_before = session.tick();
  const double elbow_before = ActualDeflection(session, elbow);
  EXPECT_LT(deflection_error(elbow, 20), 0.02);
  EXPECT_LT(deflection_error(wrist, 5), 0.02);
  while (!session.finished()) session.Step();
  const double elbow_after = ActualDeflection(session, elbow);
  EXPECT_LT(deflection_error(elbow, 40), 0.02);
  EXPECT_LT(deflection_error(wrist, 10), 0.02);
  EXPECT_GT(std::abs(elbow_before), 0.02);
  EXPECT_NEAR(elbow_after / elbow_before, 0.5, 0.05);  // the arm's pose changed a little: the lever arms too
  // Reset() starts again from the initial gains
  session.Reset();
  while (session.tick() < ticks_before) session.Step();
  EXPECT_NEAR(ActualDeflection(session, elbow), elbow_before, 1e-9);
}

TEST(ImpedanceLaw, WithoutVirtualTorquesItHoldsPositionAndSaysSo) {
  session::Session session(config::LoadScenarioText("name: no_torques\nscene: " + kZeroGravity + R"(
duration: 0.5
estimator: {enabled: false}
controllers:
  - {law: impedance, groups: all}
)",
                                                    "<test>", ""));
  while (!session.finished()) session.Step();
  EXPECT_EQ(session.command().joint_fallback.sum(), session.layout().num_joints());
  EXPECT_LT((session.truth().q - session.simulator().home_joint_positions()).cwiseAbs().maxCoeff(), 0.05);
}

// The watchdog in the closed loop: the link that carries the virtual torques to the boards is cut
// for 0.5 s (estimator.outages) while the estimator runs every 10 ms. The arm falls back to holding
// its position within the boards' 200 ms plus one law period of the cut, holds still, and returns
// to impedance control within one estimator period plus one law period of the link's return.
TEST(ImpedanceLaw, WhenTheVirtualTorquesStopTheArmHoldsWithinTheWatchdogAndOnePeriod) {
  session::Session session(config::LoadScenarioText("name: outage\nscene: " + kZeroGravity + R"(
duration: 2.0
estimator: {derivatives: exact, kinematics: fixed_base, period: 0.01, outages: [{start: 1.0, duration: 0.5}]}
decoupling: {load_torque: true}
controllers:
  - {law: impedance, groups: left_arm, gains: {stiffness: 20, damping: 4, inertia: 0.5}}
  - {law: position, groups: [torso, head, right_arm, left_leg, right_leg]}
pushes:
  - {link: l_hand, point: [0.06, 0.0, -0.01], force: [0.0, 4.0, -6.0], start: 0.3, duration: 10}
)",
                                                    "<test>", ""));
  const int elbow = session.layout().FindJoint("l_elbow");
  const double law_period = 1e-3, estimator_period = 0.01;
  double fallback_on = -1, fallback_off = -1, q_at_fallback = 0, worst_hold_motion = 0;
  while (!session.finished()) {
    session.Step();
    const double t = session.controller_input().time;
    const bool holding = session.command().joint_fallback(elbow) != 0;
    if (t < 0.05) continue;  // before the first virtual torques every joint holds
    if (t < 1.0) {
      ASSERT_FALSE(holding) << t;
    }
    if (holding && fallback_on < 0) {
      fallback_on = t;
      q_at_fallback = session.truth().q(elbow);
    }
    if (holding) worst_hold_motion = std::max(worst_hold_motion, std::abs(session.truth().q(elbow) - q_at_fallback));
    if (!holding && fallback_on > 0 && fallback_off < 0) fallback_off = t;
  }
  ASSERT_GT(fallback_on, 0);
  EXPECT_GT(fallback_on - 1.0, 0.2 - estimator_period);   // the last torques came at most one period before the cut
  EXPECT_LE(fallback_on - 1.0, 0.2 + law_period + 1e-9);  // within 200 ms + one period
  ASSERT_GT(fallback_off, 0);
  EXPECT_GE(fallback_off, 1.5 - 1e-9);
  EXPECT_LE(fallback_off - 1.5, estimator_period + law_period + 1e-9);
  EXPECT_LT(worst_hold_motion, 5e-3);  // it held (the hold is a PD: a small sag under the push)
}

// Two contacts in one sub-graph (the forearm and the hand, both reported by the skin): the
// estimator cannot observe the torques of the joints between them and gives NaN there (never a
// guess). Those joints fall back to holding their position and say so; the others stay in
// impedance control; no NaN reaches a command.
TEST(ImpedanceLaw, JointsWhoseTorqueIsUnobservableFallBackAndTheOthersDoNot) {
  session::Session session(config::LoadScenarioText("name: two_contacts\nscene: " + kZeroGravity + R"(
duration: 2.5
estimator: {derivatives: exact, kinematics: fixed_base}
plant: {static_friction: 0}
decoupling: {load_torque: true}
controllers:
  - {law: impedance, groups: left_arm, gains: {stiffness: 20, damping: 4, inertia: 0.5}}
  - {law: position, groups: [torso, head, right_arm, left_leg, right_leg]}
pushes:
  - {link: l_forearm, point: [0.0, 0.0, 0.0], force: [0.0, 0.0, -3.0], start: 0.3, duration: 10}
  - {link: l_hand, point: [0.06, 0.0, -0.01], force: [0.0, 4.0, -6.0], start: 0.3, duration: 10}
)",
                                                    "<test>", ""));
  while (!session.finished()) {
    session.Step();
    ASSERT_TRUE(session.command().joint_acceleration.allFinite()) << session.truth().time;
    ASSERT_TRUE(session.command().motor_duty.allFinite()) << session.truth().time;
  }
  int unobservable = 0, observable = 0;
  for (const std::string& name : session.robot().FindJointGroup("left_arm")->joints) {
    const int j = session.layout().FindJoint(name);
    const bool nan = std::isnan(session.controller_input().virtual_joint_torques(j));
    EXPECT_EQ(session.command().joint_fallback(j), nan ? 1 : 0) << name;
    (nan ? unobservable : observable)++;
  }
  EXPECT_GE(unobservable, 2);                                 // between the contacts: the wrist's pitch and yaw
  EXPECT_GE(observable, 3);                                   // the shoulder, measured through the F/T sensor
  EXPECT_LT(session.truth().dq.cwiseAbs().maxCoeff(), 0.02);  // and nothing runs away (settling: 0.009 rad/s)
}

TEST(ImpedanceLaw, TheWatchdogTripsWhenTheTorquesAreOlderThan200ms) {
  controllers::ControlLawSetup setup;
  setup.joints = {0};
  setup.joint_names = {"j"};
  for (const auto& g : controllers::ImpedanceLaw::Info().gains)
    setup.gains[g.name] = Eigen::VectorXd::Constant(1, g.default_value);
  controllers::ImpedanceLaw law(setup);
  sensors::SensorFrame sensors;
  sensors.joint_positions = Eigen::VectorXd::Constant(1, 0.3);
  controllers::ControllerInput input;
  input.sensors = &sensors;
  input.joint_position_reference = input.joint_velocity_reference = input.joint_acceleration_reference =
      Eigen::VectorXd::Zero(1);
  input.virtual_joint_torques = Eigen::VectorXd::Constant(1, 0.1);
  input.gravity_torques = Eigen::VectorXd::Zero(1);
  controllers::ActuatorCommand command = controllers::ActuatorCommand::Idle(1, 0);
  command.joint_acceleration = Eigen::VectorXd::Zero(1);
  command.joint_fallback = Eigen::VectorXi::Zero(1);
  input.virtual_torques_time = 1.0;
  input.time = 1.2;  // exactly the watchdog: still fresh
  law.Update(input, command);
  EXPECT_EQ(command.joint_fallback(0), 0);
  EXPECT_NEAR(command.joint_acceleration(0), (5.0 * (0 - 0.3) - 0.1) / 0.2, 1e-12);  // eq. 5.37 by hand
  input.time = 1.201;                                                                // one tick later: stale
  law.Update(input, command);
  EXPECT_EQ(command.joint_fallback(0), 1);
  EXPECT_NEAR(command.joint_acceleration(0), 0.0, 1e-9);  // holding where it is, at rest
}

// Gravity compensation (thesis Sect. 6.3): under gravity the impedance keeps a static error
// tau_g / K_d; with the compensator's tau_g (eq. 6.5, every 10 ms) as tau_hat_d it drops to a few
// percent of it.
TEST(ImpedanceLaw, GravityCompensationRemovesTheStaticError) {
  auto static_error = [](bool compensate) {
    session::Session session(config::LoadScenarioText(std::string(R"(name: gravity
scene: icub_mjcf/scene.xml
duration: 3.0
estimator: {derivatives: exact, kinematics: fixed_base}
plant: {inductance: 0, static_friction: 0}
decoupling: {load_torque: true, shaft_speed_samples: 1}
gravity_compensation: {period: 0.01, kinematics: fixed_base}
controllers:
  - law: impedance
    groups: left_arm
    gains: {stiffness: 20, damping: 4, inertia: 0.5, derivative_samples: 1, gravity_compensation: )") +
                                                          (compensate ? "1" : "0") + R"(}
    joint_gains: {l_elbow: {inertia: 0.2}, l_wrist: {inertia: 0.05, stiffness: 5, damping: 0.5}}
  - {law: position, groups: [torso, head, right_arm, left_leg, right_leg]}
)",
                                                      "<test>", ""));
    while (!session.finished()) session.Step();
    const int j = session.layout().FindJoint("l_shoulder_pitch");
    return std::abs(session.truth().q(j) - session.simulator().home_joint_positions()(j));
  };
  const double without = static_error(false), with = static_error(true);
  EXPECT_GT(without, 0.02);  // tau_g / K_d: about a newton metre over 20 N m/rad
  EXPECT_LT(with, 0.05 * without);
}

}  // namespace
}  // namespace forcesim::scenarios
