// The flat sole boxes that let a generated robot stand (models/README.md, "A new robot"): a
// foot link's collision geometry becomes one box whose bottom face lies on the sole plane (the
// x-y plane of a URDF sole frame rigidly attached to it) and whose footprint is the bounding
// rectangle, in that plane, of the link's collision geometry. A URDF foot drawn with meshes
// has no flat face the simulator could stand on; the box gives it one at the sole frame the
// robot's own controllers use.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace forcesim::models {

struct SoleSpec {
  std::string frame;               // the URDF sole frame (its z axis points into the foot)
  std::vector<std::string> links;  // the foot links whose collision geometry it replaces
};

// One piece of collision geometry as an oriented box: pose in the link frame, half extents [m]
// (a sphere or a cylinder as its bounding box).
struct LinkBox {
  Eigen::Isometry3d X_link_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();
};

// The sole box of a link: pose in the link frame (axes those of the sole frame), half extents.
// geometry: the link's collision geometry; X_link_sole: the sole frame in the link frame.
// Throws std::runtime_error when the geometry is empty or lies on the far side of the plane
// (the sole frame's z axis pointing out of the foot).
LinkBox FlatSoleBox(const std::vector<LinkBox>& geometry, const Eigen::Isometry3d& X_link_sole, double thickness);

// The 8 corners of a box in the frame its pose is given in.
std::vector<Eigen::Vector3d> BoxCorners(const LinkBox& box);

}  // namespace forcesim::models
