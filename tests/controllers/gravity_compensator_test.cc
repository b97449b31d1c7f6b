// The gravity compensator's tau_g = eta_hat(0, theta) (thesis eq. 6.5) against MuJoCo's inverse
// dynamics of the still robot (mj_inverse with q' = q'' = 0) at random postures: with gravity from
// the fixed base, and from the head IMU's accelerometer.
#include "controllers/gravity_compensator.h"

#include <gtest/gtest.h>

#include <random>

#include "estimator/robot_description.h"
#include "sim/mujoco_eigen.h"
#include "sim/simulator.h"
#include "tests/support/icub.h"
#include "tests/support/random_state.h"

namespace forcesim::controllers {
namespace {

TEST(GravityCompensator, EqualsMujocosInverseDynamicsOfTheStillRobot) {
  sim::Simulator sim(std::string(FORCESIM_MODELS_DIR) + "/icub_mjcf/icub.xml");
  const sim::RobotLayout& layout = sim.layout();
  const estimator::RobotDescription urdf = estimator::LoadRobotDescription(test_support::IcubUrdf());
  for (const bool fixed_base : {true, false}) {
    GravityCompensator gc(std::make_unique<estimator::EogModel>(
                              urdf, test_support::IcubEstimatorOptions(fixed_base, sim.gravity_in_root_link())),
                          layout.joint_names);
    std::mt19937_64 rng(9);
    double worst = 0, largest = 0;
    for (int trial = 0; trial < 20; ++trial) {
      test_support::SetRandomState(sim, rng, 0.0);  // still
      mjData* d = sim.mutable_data();
      mju_zero(d->qacc, sim.model()->nv);
      mj_inverse(sim.model(), d);  // also fills the accelerometer: -g in the IMU frame at rest
      Eigen::VectorXd q(layout.num_joints());
      for (int k = 0; k < layout.num_joints(); ++k) q(k) = d->qpos[layout.joint_qpos_adr[k]];
      const Eigen::Vector3d accelerometer = sim::Vec3(d->sensordata + layout.imu.accelerometer_adr);
      const Eigen::VectorXd& tau_g = gc.Compute(q, accelerometer);
      for (int k = 0; k < layout.num_joints(); ++k) {
        worst = std::max(worst, std::abs(tau_g(k) - d->qfrc_inverse[layout.joint_dof_adr[k]]));
        largest = std::max(largest, std::abs(tau_g(k)));
      }
    }
    EXPECT_LT(worst, 1e-9) << (fixed_base ? "fixed base" : "IMU");  // round-off of both recursions
    EXPECT_GT(largest, 5.0);                                        // the legs and torso carry real weight
  }
}

}  // namespace
}  // namespace forcesim::controllers
