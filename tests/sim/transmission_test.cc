// The iCub transmission built from models/icub/robot.yaml against hand arithmetic from the
// thesis' equations: motor angles (eq. 5.8/5.43), joint torques of a stalled shoulder motor
// through the cable differential (eq. 5.14), power conservation (eq. 5.12) and the reflected
// rotor inertia as kinetic energy (eq. 5.18).
#include "sim/transmission.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sim/brushless_motor.h"
#include "tests/support/icub.h"

namespace forcesim::sim {
namespace {

std::vector<std::string> IcubJoints() {
  std::vector<std::string> joints;
  for (const auto& g : test_support::Icub().joint_groups) joints.insert(joints.end(), g.joints.begin(), g.joints.end());
  return joints;
}

int Index(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

TEST(Transmission, IcubHasOneMotorPerJointAndTheShoulderDifferential) {
  const auto joints = IcubJoints();
  const actuation::Transmission t(test_support::Icub().actuation, joints);
  EXPECT_EQ(t.num_joints(), 32);
  EXPECT_EQ(t.num_motors(), 32);
  // eq. 5.43: J2M = M2J^-1 = [[1,0,0],[-r,r,0],[-r,r,r]], r = 65/40; shaft angles = 100 J2M q_j
  const double r = 65.0 / 40.0;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(32), theta(32);
  const int pitch = Index(joints, "l_shoulder_pitch"), roll = Index(joints, "l_shoulder_roll"),
            yaw = Index(joints, "l_shoulder_yaw");
  q(pitch) = 0.3;
  q(roll) = -0.2;
  q(yaw) = 0.5;
  t.MotorAnglesFromJointAngles(q, theta);
  const auto& blocks = t.blocks();
  const auto shoulder = std::find_if(blocks.begin(), blocks.end(), [&](const actuation::Transmission::Block& b) {
    return b.joints.size() == 3 && b.joints[0] == pitch;
  });
  ASSERT_NE(shoulder, blocks.end());
  const int m = shoulder->first_motor;
  EXPECT_NEAR(theta(m), 100 * 0.3, 1e-12);
  EXPECT_NEAR(theta(m + 1), 100 * (-r * 0.3 + r * -0.2), 1e-12);
  EXPECT_NEAR(theta(m + 2), 100 * (-r * 0.3 + r * -0.2 + r * 0.5), 1e-12);
  // an uncoupled joint: 100:1
  const int knee = Index(joints, "l_knee");
  q.setZero();
  q(knee) = 0.7;
  t.MotorAnglesFromJointAngles(q, theta);
  EXPECT_NEAR(theta.cwiseAbs().sum(), 70, 1e-12);
}

TEST(Transmission, StalledShoulderMotorTorqueThroughTheDifferential) {
  const auto joints = IcubJoints();
  const actuation::ActuationParameters& actuation = test_support::Icub().actuation;
  const actuation::Transmission t(actuation, joints);
  const int pitch = Index(joints, "l_shoulder_pitch"), roll = Index(joints, "l_shoulder_roll"),
            yaw = Index(joints, "l_shoulder_yaw");
  const auto& b = *std::find_if(t.blocks().begin(), t.blocks().end(),
                                [&](const actuation::Transmission::Block& x) { return x.joints[0] == pitch; });
  // Motor 2 stalled at 10 V: tau_m = k_t V / R (eq. 5.2, 5.3 at zero speed, steady state).
  const actuation::BrushlessMotorParameters& m2 = actuation.motors[t.motor_parameters_index()[b.first_motor + 1]];
  const actuation::MotorCurrentStep stall = actuation::StepMotorCurrent(m2, 10.0, 0.0, 10.0 / m2.resistance, 1e-3);
  const double tau_m2 = m2.torque_constant * stall.current_mean;
  EXPECT_NEAR(tau_m2, 0.0236 * 10 / 0.698, 1e-12);
  Eigen::VectorXd tau_m = Eigen::VectorXd::Zero(32), tau_j(32);
  tau_m(b.first_motor + 1) = tau_m2;
  t.JointTorquesFromMotorTorques(tau_m, tau_j);
  // eq. 5.14: tau_j = (N J2M)^T tau_m: column 2 of J2M^T = row 2 of J2M = [-r, r, 0]
  const double r = 65.0 / 40.0;
  EXPECT_NEAR(tau_j(pitch), -100 * r * tau_m2, 1e-9);
  EXPECT_NEAR(tau_j(roll), 100 * r * tau_m2, 1e-9);
  EXPECT_NEAR(tau_j(yaw), 0, 1e-12);
  EXPECT_NEAR(tau_j.cwiseAbs().sum(), 2 * 100 * r * tau_m2, 1e-9);  // nothing elsewhere
}

TEST(Transmission, PowerIsConservedAndReflectedInertiaIsTheRotorsKineticEnergy) {
  const auto joints = IcubJoints();
  const actuation::ActuationParameters& actuation = test_support::Icub().actuation;
  const actuation::Transmission t(actuation, joints);
  Eigen::VectorXd I_m(32);
  for (int k = 0; k < 32; ++k) I_m(k) = actuation.motors[t.motor_parameters_index()[k]].rotor_inertia;
  const Eigen::MatrixXd I_r = t.ReflectedDiagonal(I_m);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd dq(32), tau_m(32), dtheta(32), tau_j(32);
    for (int k = 0; k < 32; ++k) dq(k) = n(rng), tau_m(k) = n(rng);
    t.MotorAnglesFromJointAngles(dq, dtheta);  // linear: speeds map like angles
    t.JointTorquesFromMotorTorques(tau_m, tau_j);
    // eq. 5.12: tau_m^T dtheta_m = tau_j^T dq_j
    EXPECT_NEAR(tau_m.dot(dtheta), tau_j.dot(dq), 1e-9 * (1 + std::abs(tau_j.dot(dq))));
    // eq. 5.18: 1/2 dq^T (G^T I_m G) dq = sum 1/2 I_m dtheta^2
    EXPECT_NEAR(dq.dot(I_r * dq), (I_m.array() * dtheta.array().square()).sum(), 1e-12);
  }
  // The shoulder's reflected inertia is full (eq. 5.18), of the order of N^2 I_m = 0.092 kg m^2.
  const int pitch = Index(joints, "l_shoulder_pitch"), roll = Index(joints, "l_shoulder_roll");
  EXPECT_GT(std::abs(I_r(pitch, roll)), 0.1);
  EXPECT_NEAR(I_r(Index(joints, "l_knee"), Index(joints, "l_knee")), 100 * 100 * 9.2e-6, 1e-12);
  EXPECT_LT((I_r - I_r.transpose()).norm(), 1e-15);
}

// The joint angles the motor encoders imply: q_j = G^-1 theta_m inverts theta_m = G q_j, checked
// against the dense G (an independent product) on random angles.
TEST(Transmission, JointAnglesFromMotorAnglesInvertTheCoupling) {
  const auto joints = IcubJoints();
  const actuation::Transmission t(test_support::Icub().actuation, joints);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(32), theta(32), q_back(32);
    for (int k = 0; k < 32; ++k) q(k) = n(rng);
    t.MotorAnglesFromJointAngles(q, theta);
    EXPECT_LT((theta - t.joint_to_motor() * q).norm(), 1e-9 * theta.norm());
    t.JointAnglesFromMotorAngles(theta, q_back);
    EXPECT_LT((q_back - q).norm(), 1e-12 * q.norm()) << trial;
  }
}

TEST(Transmission, BadTransmissionsAreNamedErrors) {
  const auto joints = IcubJoints();
  auto expect = [&](const actuation::ActuationParameters& a, const std::string& fragment) {
    try {
      actuation::Transmission t(a, joints);
      ADD_FAILURE() << "no error, expected: " << fragment;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  actuation::ActuationParameters singular = test_support::Icub().actuation;
  singular.transmissions[0].motor_to_joint.row(2) = singular.transmissions[0].motor_to_joint.row(1);
  expect(singular, "transmission 'l_shoulder': coupling matrix is singular");
  actuation::ActuationParameters no_motor = test_support::Icub().actuation;
  no_motor.transmissions[0].motors[1] = "ghost";
  expect(no_motor, "motor 'ghost' has no parameters");
  actuation::ActuationParameters twice = test_support::Icub().actuation;
  twice.transmissions[1].joints[0] = "l_shoulder_pitch";
  expect(twice, "joint 'l_shoulder_pitch' is already driven by transmission 'l_shoulder'");
  actuation::ActuationParameters missing = test_support::Icub().actuation;
  missing.transmissions.pop_back();
  expect(missing, "is in no transmission");
}

}  // namespace
}  // namespace forcesim::sim
