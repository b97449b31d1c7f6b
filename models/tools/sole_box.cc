#include "models/tools/sole_box.h"

#include <limits>
#include <stdexcept>

namespace forcesim::models {

std::vector<Eigen::Vector3d> BoxCorners(const LinkBox& box) {
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d sign((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
    corners.push_back(box.X_link_box * Eigen::Vector3d(sign.cwiseProduct(box.half_size)));
  }
  return corners;
}

LinkBox FlatSoleBox(const std::vector<LinkBox>& geometry, const Eigen::Isometry3d& X_link_sole, double thickness) {
  if (geometry.empty()) throw std::runtime_error("has no collision geometry to take a footprint from");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  const Eigen::Isometry3d X_sole_link = X_link_sole.inverse();
  for (const LinkBox& g : geometry)
    for (const Eigen::Vector3d& corner : BoxCorners(g)) {
      const Eigen::Vector3d p = X_sole_link * corner;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  if ((lo.z() + hi.z()) / 2 <= 0)
    throw std::runtime_error(
        "its collision geometry lies below the sole plane (centre at z = " + std::to_string((lo.z() + hi.z()) / 2) +
        " m in the sole frame); expected the sole frame's z axis to point into the foot");
  LinkBox box;
  box.half_size << (hi.x() - lo.x()) / 2, (hi.y() - lo.y()) / 2, thickness / 2;
  // centre on the footprint's middle, the bottom face on z = 0 of the sole frame
  box.X_link_box = X_link_sole * Eigen::Translation3d((lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, thickness / 2);
  return box;
}

}  // namespace forcesim::models
