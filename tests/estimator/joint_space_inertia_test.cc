// The links' joint-space inertia by the composite-rigid-body algorithm on the URDF against
// MuJoCo's own mass matrix of the generated fixed-base model (armature removed), at random poses.
#include "estimator/joint_space_inertia.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/simulator.h"
#include "tests/support/icub.h"
#include "tests/support/random_state.h"

namespace forcesim::estimator {
namespace {

TEST(JointSpaceInertia, EqualsMujocosMassMatrixOfTheFixedBaseIcub) {
  const RobotDescription urdf = LoadRobotDescription(test_support::IcubUrdf());
  JointSpaceInertia crba(urdf);
  ASSERT_EQ(crba.num_joints(), 32);
  sim::Simulator sim(std::string(FORCESIM_MODELS_DIR) + "/icub_mjcf/icub.xml");
  mjModel* m = sim.mutable_model();
  for (int i = 0; i < m->nv; ++i) m->dof_armature[i] = 0;  // the links alone
  const sim::RobotLayout& layout = sim.layout();
  std::vector<int> dof(32);
  for (int k = 0; k < 32; ++k) dof[k] = layout.joint_dof_adr[layout.FindJoint(crba.joint_names()[k])];
  std::mt19937_64 rng(5);
  Eigen::MatrixXd M(32, 32), M_mujoco(m->nv, m->nv);
  double worst = 0, largest = 0;
  for (int trial = 0; trial < 20; ++trial) {
    test_support::SetRandomState(sim, rng);
    mj_forward(m, sim.mutable_data());
    mj_fullM(m, M_mujoco.data(), sim.data()->qM);
    Eigen::VectorXd q(32);
    for (int k = 0; k < 32; ++k)
      q(k) = sim.data()->qpos[layout.joint_qpos_adr[layout.FindJoint(crba.joint_names()[k])]];
    crba.Compute(q, M);
    for (int a = 0; a < 32; ++a)
      for (int b = 0; b < 32; ++b) {
        worst = std::max(worst, std::abs(M(a, b) - M_mujoco(dof[a], dof[b])));
        largest = std::max(largest, std::abs(M(a, b)));
      }
  }
  // the generator's principal-axis inertias round at 1e-15 relative; 1e-10 kg m^2 is round-off
  EXPECT_LT(worst, 1e-10) << "largest entry " << largest;
  EXPECT_GT(largest, 0.1);
}

}  // namespace
}  // namespace forcesim::estimator
