#include "models/tools/standing_pose.h"

#include <algorithm>
#include <stdexcept>

#include "models/tools/link_poses.h"

namespace forcesim::models {
namespace {

constexpr double kFlat = 1e-6;  // [m], [rad]

Eigen::Vector3d CentreOfMass(const estimator::RobotDescription& robot, const std::vector<Eigen::Isometry3d>& X) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0;
  for (size_t l = 0; l < robot.links.size(); ++l) {
    sum += robot.links[l].mass * (X[l] * robot.links[l].com_in_link);
    mass += robot.links[l].mass;
  }
  return sum / mass;
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Convex hull (Andrew's monotone chain), counter-clockwise.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(hull[k - 1] - hull[k - 2], p[i - 1] - hull[k - 2]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// Signed distance from x to the edges of a counter-clockwise convex polygon (> 0 inside).
double InsideMargin(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& x) {
  double margin = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d edge = hull[(i + 1) % hull.size()] - hull[i];
    margin = std::min(margin, Cross(edge, x - hull[i]) / edge.norm());
  }
  return margin;
}

}  // namespace

StandingPose StandOnSoles(const estimator::RobotDescription& robot, const std::map<std::string, double>& q,
                          const std::vector<int>& sole_frames, const std::vector<PlacedSoleBox>& boxes) {
  if (sole_frames.empty()) throw std::runtime_error("no sole frames to stand on");
  const std::vector<Eigen::Isometry3d> X_root = LinkPosesInRoot(robot, q);
  // first sole: flat with its x axis along world x, so world <- root = world <- sole * sole <- root
  const Eigen::Isometry3d X_sole_root = X_root[sole_frames[0]].inverse();
  StandingPose stand;
  stand.X_world_root = X_sole_root;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int s : sole_frames) centre += (stand.X_world_root * X_root[s]).translation();
  centre /= sole_frames.size();
  stand.X_world_root.pretranslate(-Eigen::Vector3d(centre.x(), centre.y(), 0));
  for (int s : sole_frames) {
    const Eigen::Isometry3d X = stand.X_world_root * X_root[s];
    stand.worst_sole_height = std::max(stand.worst_sole_height, std::abs(X.translation().z()));
    stand.worst_sole_tilt = std::max(stand.worst_sole_tilt, std::acos(std::clamp(X.linear()(2, 2), -1.0, 1.0)));
    if (stand.worst_sole_height > kFlat || stand.worst_sole_tilt > kFlat)
      throw std::runtime_error("sole '" + robot.links[s].name + "' is not flat on the floor in this posture (" +
                               std::to_string(X.translation().z()) + " m high, tilted " +
                               std::to_string(std::acos(std::clamp(X.linear()(2, 2), -1.0, 1.0))) +
                               " rad); expected joint angles that put every sole on one plane");
  }
  std::vector<Eigen::Vector2d> footprint;
  for (const PlacedSoleBox& b : boxes)
    for (const Eigen::Vector3d& corner : BoxCorners(b.box))
      footprint.push_back((stand.X_world_root * X_root[b.link] * corner).head<2>());
  stand.com_in_world = stand.X_world_root * CentreOfMass(robot, X_root);
  stand.balance_margin = InsideMargin(ConvexHull(footprint), stand.com_in_world.head<2>());
  if (stand.balance_margin <= 0)
    throw std::runtime_error("the centre of mass is " + std::to_string(-stand.balance_margin) +
                             " m outside the support polygon of the soles; expected a posture in static balance");
  return stand;
}

}  // namespace forcesim::models
