// Torque control on the virtual joint torques through the decoupled motor input (thesis eq. 5.31)
// in the closed loop: a free elbow with tau_d settles at the velocity (tau_d - tau_hat) / D_d of
// eq. 5.32 (gravity off, plant = nominal model, the decoupling's load term on), within 2 %. With
// the integral of eq. 5.34, the torque error a neglected load term leaves at rest is removed.
#include "controllers/torque_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>

#include "scenarios/config/scenario.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios {
namespace {

// The left arm in torque control in zero gravity (tau_d 0, I_d 0.5, D_d 5 unless joint_gains say
// otherwise), the plant equal to the nominal model but for the motors' inductance and friction.
config::Scenario FreeLeftArm(double duration, const std::string& joint_gains) {
  return config::LoadScenarioText("name: torque\nscene: " + std::string(FORCESIM_TEST_DATA_DIR) +
                                      "/icub_zero_gravity.xml\nduration: " + std::to_string(duration) + R"(
estimator: {derivatives: exact, kinematics: fixed_base}
plant: {inductance: 0, static_friction: 0}
decoupling: {load_torque: true, shaft_speed_samples: 1}
controllers:
  - {law: torque, groups: [left_arm], gains: {torque: 0, inertia: 0.5, damping: 5, derivative_samples: 1},
     joint_gains: )" + joint_gains +
                                      R"(}
  - {law: position, groups: [torso, head, right_arm, left_leg, right_leg]}
)",
                                  "<test>", "");
}

TEST(TorqueLaw, AFreeJointSettlesAtTheTorqueErrorOverTheDamping) {
  session::Session session(FreeLeftArm(1.2, "{l_elbow: {torque: 0.3, inertia: 0.2, damping: 1}}"));
  while (!session.finished()) session.Step();
  const int elbow = session.layout().FindJoint("l_elbow");
  // I_d / D_d = 0.2 s: after 1.2 s the transient is e^-6 of the way
  const double tau_hat = session.controller_input().virtual_joint_torques(elbow);
  EXPECT_NEAR(session.truth().dq(elbow), (0.3 - tau_hat) / 1.0, 0.02 * 0.3);
  EXPECT_NEAR(session.truth().dq(elbow), 0.3, 0.05 * 0.3);  // tau_hat small: the elbow carries only its own load
  EXPECT_EQ(session.command().joint_fallback(elbow), 0);
}

// The same on the coupled shoulder (three motors through the differential, eq. 5.42): each joint
// settles at its own (tau_d - tau_hat) / D_d, the decoupling keeping them apart.
TEST(TorqueLaw, TheCoupledShoulderSettlesAtTheTorqueErrorsOverTheDamping) {
  session::Session session(FreeLeftArm(1.0,
                                       "{l_shoulder_pitch: {torque: 0.2, inertia: 0.1, damping: 1}, "
                                       "l_shoulder_roll: {torque: -0.15, inertia: 0.1, damping: 1}, "
                                       "l_shoulder_yaw: {torque: 0.1, inertia: 0.05, damping: 0.5}}"));
  while (!session.finished()) session.Step();
  // I_d / D_d = 0.1 s: after 1 s the transient is e^-10 of the way
  for (const auto& [name, tau_d, damping] :
       {std::tuple{"l_shoulder_pitch", 0.2, 1.0}, std::tuple{"l_shoulder_roll", -0.15, 1.0},
        std::tuple{"l_shoulder_yaw", 0.1, 0.5}}) {
    const int j = session.layout().FindJoint(name);
    const double tau_hat = session.controller_input().virtual_joint_torques(j);
    const double expected = (tau_d - tau_hat) / damping;
    EXPECT_NEAR(session.truth().dq(j), expected, 0.02 * std::abs(expected)) << name;
    EXPECT_GT(std::abs(expected), 0.05) << name;
  }
}

// The integral variant (eq. 5.34) in the closed loop. The elbow, in torque control under gravity,
// turns until gravity's torque matches tau_d and stops there. Without the decoupling's load term
// (as the real robot ran) theta'' != y under a load, so at rest the proportional law leaves a torque
// error e = I_d y: the negative control. With the integral the joint can rest only where the
// error is zero. (ki = 2 1/s: the gravity 'spring' of the elbow is weak, and a larger ki rings for
// longer than the 10 s run.)
struct Rest {
  double torque_error = 0;  // tau_d - tau_true at the end [N m]
  double speed = 0;         // |dq| of the elbow at the end [rad/s]
};
Rest ElbowInTorqueControl(double ki) {
  session::Session session(config::LoadScenarioText(R"(name: torque_integral
scene: icub_mjcf/scene.xml
duration: 10.0
estimator: {derivatives: exact, kinematics: fixed_base}
plant: {inductance: 0, static_friction: 0}
decoupling: {load_torque: false, shaft_speed_samples: 1}
controllers:
  - {law: torque, groups: l_elbow, gains: {torque: 0.4, inertia: 0.2, damping: 1, derivative_samples: 1, integral_limit: 100, ki: )" +
                                                        std::to_string(ki) + R"(}}
  - {law: position, groups: [torso, head, right_arm, left_leg, right_leg, l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw,
                             l_wrist_prosup, l_wrist_pitch, l_wrist_yaw]}
)",
                                                    "<test>", ""));
  while (!session.finished()) session.Step();
  const int elbow = session.layout().FindJoint("l_elbow");
  return {session.command().desired_torque(elbow) - session.truth().joint_torque(elbow),
          std::abs(session.truth().dq(elbow))};
}

TEST(TorqueLaw, TheTorqueIntegralRemovesTheErrorOfANeglectedLoadTerm) {
  const Rest proportional = ElbowInTorqueControl(0);
  const Rest integral = ElbowInTorqueControl(2);
  EXPECT_GT(std::abs(proportional.torque_error), 0.1);  // the mismatch shows: 0.27 N m of 0.4
  EXPECT_LT(std::abs(integral.torque_error), 0.02 * 0.4);
  EXPECT_LT(integral.speed, 1e-3);
}

}  // namespace
}  // namespace forcesim::scenarios
