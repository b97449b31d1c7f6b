#include "models/tools/link_poses.h"

#include <stdexcept>

namespace forcesim::models {
namespace {

Eigen::Isometry3d JointMotion(const estimator::JointDescription& joint, double q) {
  Eigen::Isometry3d X = joint.X_parent_child;
  if (joint.movable()) X.rotate(Eigen::AngleAxisd(q, joint.axis_in_child));
  return X;
}

// The links from the root down to `link`, root first.
std::vector<int> PathFromRoot(const estimator::RobotDescription& robot, int link) {
  std::vector<int> path;
  for (int l = link; l >= 0;
       l = robot.links[l].parent_joint < 0 ? -1 : robot.joints[robot.links[l].parent_joint].parent_link)
    path.insert(path.begin(), l);
  return path;
}

}  // namespace

std::vector<Eigen::Isometry3d> LinkPosesInRoot(const estimator::RobotDescription& robot,
                                               const std::map<std::string, double>& q) {
  std::vector<Eigen::Isometry3d> X(robot.links.size(), Eigen::Isometry3d::Identity());
  std::vector<int> stack = {robot.root_link};
  while (!stack.empty()) {
    const int parent = stack.back();
    stack.pop_back();
    for (int j : robot.links[parent].child_joints) {
      const estimator::JointDescription& joint = robot.joints[j];
      const auto it = q.find(joint.name);
      X[joint.child_link] = X[parent] * JointMotion(joint, it == q.end() ? 0.0 : it->second);
      stack.push_back(joint.child_link);
    }
  }
  return X;
}

Eigen::Isometry3d RigidTransform(const estimator::RobotDescription& robot, int a, int b) {
  const std::vector<int> to_a = PathFromRoot(robot, a), to_b = PathFromRoot(robot, b);
  size_t common = 0;
  while (common + 1 < to_a.size() && common + 1 < to_b.size() && to_a[common + 1] == to_b[common + 1]) ++common;
  // every joint below the common ancestor on either path must be fixed
  for (const std::vector<int>* path : {&to_a, &to_b})
    for (size_t k = common + 1; k < path->size(); ++k) {
      const estimator::JointDescription& joint = robot.joints[robot.links[(*path)[k]].parent_joint];
      if (joint.movable())
        throw std::runtime_error("links '" + robot.links[a].name + "' and '" + robot.links[b].name +
                                 "' are not rigidly joined: movable joint '" + joint.name + "' lies between them");
    }
  const std::vector<Eigen::Isometry3d> X = LinkPosesInRoot(robot, {});
  return X[a].inverse() * X[b];
}

}  // namespace forcesim::models
