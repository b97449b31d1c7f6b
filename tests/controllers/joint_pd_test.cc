// The joint PID law (controllers/joint_pd.h) holding the robot against gravity, which it does not
// model: at rest its torque is the joint's static torque, so the proportional term alone leaves the
// steady error tau / kp (checked against the truth's transmitted torque), the integral removes it,
// and a tight integral_limit keeps it (the clamp is the negative control).
#include "controllers/joint_pd.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/config/scenario.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios {
namespace {

struct Held {
  double error = 0;         // q_ref - q at the end [rad]
  double joint_torque = 0;  // the truth's transmitted torque at the end [N m]
};

Held HoldShoulderPitch(const std::string& gains) {
  session::Session session(config::LoadScenarioText(R"(name: hold
scene: icub_mjcf/scene.xml
duration: 4.0
estimator: {enabled: false}
actuation: ideal_joint_torque
controllers:
  - {law: joint_pd, groups: all, gains: )" + gains + "}\n",
                                                    "<test>", ""));
  while (!session.finished()) session.Step();
  const int j = session.layout().FindJoint("l_shoulder_pitch");
  return {session.simulator().home_joint_positions()(j) - session.truth().q(j), session.truth().joint_torque(j)};
}

TEST(JointPd, TheIntegralRemovesTheSteadyErrorTheProportionalTermLeaves) {
  const Held pd = HoldShoulderPitch("{kp: 60, kd: 2}");
  EXPECT_GT(std::abs(pd.error), 0.01);  // [rad]: the arm's gravity torque over 60 N m/rad
  // at rest the law's torque kp e is what the joint transmits
  EXPECT_NEAR(60 * pd.error, pd.joint_torque, 0.02 * std::abs(pd.joint_torque));

  const Held pid = HoldShoulderPitch("{kp: 60, kd: 2}, joint_gains: {l_shoulder_pitch: {ki: 100}}");
  EXPECT_LT(std::abs(pid.error), 0.02 * std::abs(pd.error));

  const double limit = 0.1 * std::abs(pd.joint_torque);  // [N m]
  const Held clamped = HoldShoulderPitch(
      "{kp: 60, kd: 2}, joint_gains: {l_shoulder_pitch: {ki: 100, integral_limit: " + std::to_string(limit) + "}}");
  // at rest kp e + the clamped integral carry the joint's torque
  EXPECT_NEAR(60 * clamped.error + std::copysign(limit, clamped.joint_torque), clamped.joint_torque,
              0.02 * std::abs(clamped.joint_torque));
  EXPECT_GT(std::abs(clamped.error), 0.5 * std::abs(pd.error));
}

}  // namespace
}  // namespace forcesim::scenarios
