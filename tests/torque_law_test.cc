// Torque control on the virtual joint torques through the decoupled motor input (thesis eq. 5.31)
// in the closed loop: a free elbow with tau_d settles at the velocity (tau_d - tau_hat) / D_d of
// eq. 5.32 (gravity off, plant = nominal model, the decoupling's load term on), within 2 %.
#include "controllers/torque_law.h"

#include <gtest/gtest.h>

#include "scenarios/scenario.h"
#include "scenarios/session.h"

namespace forcesim::scenarios {
namespace {

TEST(TorqueLaw, AFreeJointSettlesAtTheTorqueErrorOverTheDamping) {
  Session session(LoadScenarioText("name: torque\nscene: " + std::string(FORCESIM_TEST_DATA_DIR) + R"(/icub_zero_gravity.xml
duration: 1.2
estimator: {derivatives: exact, kinematics: fixed_base}
plant: {inductance: 0, static_friction: 0}
decoupling: {load_torque: true, shaft_speed_samples: 1}
controllers:
  - {law: torque, groups: [left_arm], gains: {torque: 0, inertia: 0.5, damping: 5, derivative_samples: 1},
     joint_gains: {l_elbow: {torque: 0.3, inertia: 0.2, damping: 1}}}
  - {law: position, groups: [torso, head, right_arm, left_leg, right_leg]}
)", "<test>", ""));
  while (!session.finished()) session.Step();
  const int elbow = session.layout().FindJoint("l_elbow");
  // I_d / D_d = 0.2 s: after 1.2 s the transient is e^-6 of the way
  const double tau_hat = session.controller_input().virtual_joint_torques(elbow);
  EXPECT_NEAR(session.truth().dq(elbow), (0.3 - tau_hat) / 1.0, 0.02 * 0.3);
  EXPECT_NEAR(session.truth().dq(elbow), 0.3, 0.05 * 0.3);  // tau_hat small: the elbow carries only its own load
  EXPECT_EQ(session.command().joint_fallback(elbow), 0);
}

}  // namespace
}  // namespace forcesim::scenarios
