// Random robot states for tests and benchmarks (seeded by the caller): joints inside their limits
// with 0.05 rad of margin, a random base orientation for a floating base, random velocities,
// resampled until nothing is in contact; and random motor torques within the effort limits.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>

#include "sim/simulator.h"

namespace forcesim::test_support {

inline void SetRandomState(sim::Simulator& sim, std::mt19937_64& rng, double velocity_scale = 1.0) {
  std::uniform_real_distribution<double> u(-1, 1);
  const mjModel* m = sim.model();
  mjData* d = sim.mutable_data();
  const sim::RobotLayout& layout = sim.layout();
  do {
    mj_resetData(m, d);
    for (int k = 0; k < layout.num_joints(); ++k) {
      const int j = layout.joint_id[k];
      const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
      d->qpos[layout.joint_qpos_adr[k]] = lo + 0.05 + (hi - lo - 0.1) * (0.5 + 0.5 * u(rng));
    }
    if (layout.floating_base) {
      const Eigen::Quaterniond q(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized());
      mjtNum* quat = d->qpos + layout.free_joint_qpos_adr + 3;
      quat[0] = q.w();
      quat[1] = q.x();
      quat[2] = q.y();
      quat[3] = q.z();
    }
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = velocity_scale * u(rng);
    mj_forward(m, d);
  } while (d->ncon > 0);
}

// Motor torques of `fraction` x a uniform draw in [-1, 1] x each joint's effort limit (at most 100 N m).
inline void CommandRandomTorques(sim::Simulator& sim, std::mt19937_64& rng, double fraction = 0.2) {
  std::uniform_real_distribution<double> u(-1, 1);
  const sim::RobotLayout& layout = sim.layout();
  Eigen::VectorXd tau(layout.num_joints());
  // efforts of 5e4 (iCubGenova02) or 1e9 N m (ergoCub's fingers) are icub-models' "no limit": capped
  // at 100 N m, above every effort the thesis iCub's URDF gives (84 N m)
  for (int k = 0; k < layout.num_joints(); ++k)
    tau(k) = fraction * u(rng) * std::min(layout.joint_effort_limit[k], 100.0);
  sim.SetJointTorqueCommand(tau);
}

// A push on `link` from `start` for 1 s: a point within 0.1 m of the link origin, a force of up
// to 20 N and a couple of up to 1 N m per world axis.
inline sim::Push RandomPush(const std::string& link, std::mt19937_64& rng, double start) {
  std::uniform_real_distribution<double> u(-1, 1);
  sim::Push push;
  push.link = link;
  push.point_in_link << 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng);
  push.force_world << 20 * u(rng), 20 * u(rng), 20 * u(rng);
  push.torque_world << u(rng), u(rng), u(rng);
  push.start_time = start;
  push.duration = 1;
  return push;
}

}  // namespace forcesim::test_support
