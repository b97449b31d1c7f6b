// The ground truth of one instant from MuJoCo's state after mj_step2 (see truth_frame.h
// for every direction and frame).
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "sim/push.h"
#include "sim/robot_layout.h"
#include "sim/truth_frame.h"

namespace forcesim::sim {

void SizeTruthFrame(const mjModel* m, const RobotLayout& layout, TruthFrame& truth);

// qpos_at_t, qvel_at_t: the state the step started from (MuJoCo has already integrated
// d->qpos, d->qvel to the next instant). Allocation-free once sized.
void ExtractGroundTruth(const mjModel* m, const mjData* d, const RobotLayout& layout,
                        const std::vector<ResolvedPush>& active_pushes, const mjtNum* qpos_at_t,
                        const mjtNum* qvel_at_t, TruthFrame& truth);

// Wrench on body b's subtree from a MuJoCo com-based 6-vector ([torque, force] about the
// subtree centre of mass of b's tree, world orientation), with the torque about point p.
spatial::Wrench ComBasedToWrenchAt(const mjModel* m, const mjData* d, int b, const mjtNum* com_based,
                                   const Eigen::Vector3d& p);

}  // namespace forcesim::sim
