// The links' joint-space inertia matrix M(q) of a robot whose root link is held fixed, by the
// composite-rigid-body algorithm (Featherstone, Rigid Body Dynamics Algorithms, 2008, Sect. 6.2),
// from the robot's own description (URDF). This is I_j(theta_j) of thesis eq. 5.4: the link
// inertia that the decoupled motor input of eq. 5.25 reflects onto the motors. The motors' rotor
// inertia is not in it (that is the transmission's, eq. 5.18).
//
// Spatial vectors are angular-first, in each link's frame about its origin.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "estimator/robot_description.h"

namespace forcesim::estimator {

class JointSpaceInertia {
 public:
  explicit JointSpaceInertia(const RobotDescription& robot);

  // Movable joints in URDF order: the order of q and of M's rows and columns.
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  int num_joints() const { return static_cast<int>(joint_names_.size()); }

  // M(q) [kg m^2], num_joints() square. Allocation-free once M has that size.
  void Compute(const Eigen::VectorXd& q, Eigen::MatrixXd& M);

 private:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  struct Link {
    int parent = -1;  // index into links_ (tree order: parents first)
    int joint = -1;   // movable joint index (into q), -1 for a fixed joint or the root
    Eigen::Isometry3d X_parent_zero = Eigen::Isometry3d::Identity();  // pose in the parent at q = 0
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                  // in this link's frame
    Matrix6d inertia = Matrix6d::Zero();  // spatial inertia about the link origin, link frame
  };
  std::vector<Link> links_;
  std::vector<int> link_of_joint_;
  std::vector<std::string> joint_names_;
  std::vector<Matrix6d> X_link_parent_;  // motion transform parent -> link at q (per link)
  std::vector<Matrix6d> composite_;      // composite inertia of the subtree (per link)
};

}  // namespace forcesim::estimator
