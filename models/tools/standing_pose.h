// The standing keyframe of a floating robot: the base pose that puts its soles flat on the
// floor (z = 0) at given joint angles, and the static balance check (the centre of mass above
// the support polygon, the convex hull of the sole boxes' footprints).
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "estimator/robot_description.h"
#include "models/tools/sole_box.h"

namespace forcesim::models {

struct StandingPose {
  Eigen::Isometry3d X_world_root = Eigen::Isometry3d::Identity();
  Eigen::Vector3d com_in_world = Eigen::Vector3d::Zero();  // [m]
  double balance_margin = 0;  // [m] distance from the COM's ground projection to the support polygon's edge
  double worst_sole_height = 0, worst_sole_tilt = 0;  // [m], [rad] over the soles: 0 when all are flat
};

// A sole box on its link, as FlatSoleBox made it.
struct PlacedSoleBox {
  int link = -1;
  LinkBox box;  // in the link frame
};

// The base pose with the first sole's frame on the floor, its x axis along world +x, and the
// soles' origins centred on the world origin; q: joint angles [rad] (others 0). Throws
// std::runtime_error when a sole is higher or tilted by more than 1e-6 m or rad (the posture
// does not put the feet flat) or the centre of mass is outside the support polygon.
StandingPose StandOnSoles(const estimator::RobotDescription& robot, const std::map<std::string, double>& q,
                          const std::vector<int>& sole_frames, const std::vector<PlacedSoleBox>& boxes);

}  // namespace forcesim::models
