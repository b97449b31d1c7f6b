// Forward kinematics on a URDF description, for the generator's placement rules (sole boxes,
// the standing keyframe): every link's pose in the root link frame at given joint angles.
// A revolute joint moves its child by a rotation q about its axis, after the joint origin:
// X_parent_child(q) = X_parent_child(0) * Rot(axis_in_child, q) (URDF joint convention).
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "estimator/robot_description.h"

namespace forcesim::models {

// X_root_link for every link (index = link index); joints not in `q` are at 0 [rad].
std::vector<Eigen::Isometry3d> LinkPosesInRoot(const estimator::RobotDescription& robot,
                                               const std::map<std::string, double>& q);

// The pose of link b in link a's frame when only fixed joints join them; throws
// std::runtime_error naming the movable joint in between otherwise.
Eigen::Isometry3d RigidTransform(const estimator::RobotDescription& robot, int a, int b);

}  // namespace forcesim::models
