#include "estimator/joint_space_inertia.h"

#include <Eigen/Geometry>
#include <functional>
#include <stdexcept>

namespace forcesim::estimator {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace

JointSpaceInertia::JointSpaceInertia(const RobotDescription& robot) {
  // Tree order from the root, parents before children; movable joints keep URDF order.
  std::vector<int> link_index(robot.links.size(), -1);
  for (const JointDescription& j : robot.joints)
    if (j.movable()) joint_names_.push_back(j.name);
  link_of_joint_.assign(joint_names_.size(), -1);
  std::function<void(int, int)> visit = [&](int l, int parent) {
    const LinkDescription& d = robot.links[l];
    Link link;
    link.parent = parent;
    if (d.parent_joint >= 0) {
      const JointDescription& j = robot.joints[d.parent_joint];
      link.X_parent_zero = j.X_parent_child;
      link.axis = j.axis_in_child;
      if (j.movable()) {
        for (size_t k = 0; k < joint_names_.size(); ++k)
          if (joint_names_[k] == j.name) link.joint = static_cast<int>(k);
      }
    }
    // Spatial inertia about the origin: [I_c + m c~ c~^T, m c~; m c~^T, m 1].
    const Eigen::Matrix3d c = Skew(d.com_in_link);
    link.inertia.topLeftCorner<3, 3>() = d.inertia_about_com_in_link + d.mass * c * c.transpose();
    link.inertia.topRightCorner<3, 3>() = d.mass * c;
    link.inertia.bottomLeftCorner<3, 3>() = d.mass * c.transpose();
    link.inertia.bottomRightCorner<3, 3>() = d.mass * Eigen::Matrix3d::Identity();
    const int me = static_cast<int>(links_.size());
    links_.push_back(link);
    if (link.joint >= 0) link_of_joint_[link.joint] = me;
    for (int j : d.child_joints) visit(robot.joints[j].child_link, me);
  };
  visit(robot.root_link, -1);
  X_link_parent_.assign(links_.size(), Matrix6d::Identity());
  composite_.assign(links_.size(), Matrix6d::Zero());
}

void JointSpaceInertia::Compute(const Eigen::VectorXd& q, Eigen::MatrixXd& M) {
  const int n = num_joints();
  if (q.size() != n)
    throw std::invalid_argument("JointSpaceInertia: expected " + std::to_string(n) + " joint positions");
  if (M.rows() != n || M.cols() != n) M.resize(n, n);
  // Link poses in their parents, as motion transforms parent -> link: [E, 0; -E r~, E] with E the
  // rotation from parent to link coordinates and r the link origin in the parent.
  for (size_t l = 1; l < links_.size(); ++l) {
    const Link& link = links_[l];
    Eigen::Matrix3d R = link.X_parent_zero.linear();
    if (link.joint >= 0) R = R * Eigen::AngleAxisd(q(link.joint), link.axis).toRotationMatrix();
    const Eigen::Matrix3d E = R.transpose();
    Matrix6d& X = X_link_parent_[l];
    X.topLeftCorner<3, 3>() = E;
    X.topRightCorner<3, 3>().setZero();
    X.bottomLeftCorner<3, 3>() = -E * Skew(link.X_parent_zero.translation());
    X.bottomRightCorner<3, 3>() = E;
  }
  // Composite inertias, leaves first: I_c(parent) += X^T I_c(link) X.
  for (size_t l = 0; l < links_.size(); ++l) composite_[l] = links_[l].inertia;
  for (size_t l = links_.size() - 1; l >= 1; --l)
    composite_[links_[l].parent] += X_link_parent_[l].transpose() * composite_[l] * X_link_parent_[l];
  // M_ii = S_i^T I_c S_i; walking up, M_ij = S_j^T (X^T ... F).
  M.setZero();
  for (int i = 0; i < n; ++i) {
    int l = link_of_joint_[i];
    Vector6d S;
    S << links_[l].axis, Eigen::Vector3d::Zero();
    Vector6d F = composite_[l] * S;
    M(i, i) = S.dot(F);
    while (links_[l].parent >= 0) {
      F = X_link_parent_[l].transpose() * F;
      l = links_[l].parent;
      const int j = links_[l].joint;
      if (j < 0) continue;
      Vector6d S_j;
      S_j << links_[l].axis, Eigen::Vector3d::Zero();
      M(i, j) = M(j, i) = S_j.dot(F);
    }
  }
}

}  // namespace forcesim::estimator
