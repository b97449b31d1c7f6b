// Joint position references of a scenario, evaluated per tick without allocation.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "scenarios/config/scenario.h"

namespace forcesim::scenarios::session {

class JointTrajectory {
 public:
  // joint_names: the simulator's joint order; home: the keyframe positions (used for joints
  // without a reference and for omitted offsets).
  JointTrajectory(const std::vector<config::JointReference>& references, const std::vector<std::string>& joint_names,
                  const Eigen::VectorXd& home);

  // q_ref [rad] and dq_ref [rad/s] at time t [s].
  void Evaluate(double t, Eigen::VectorXd& q_ref, Eigen::VectorXd& dq_ref) const;
  // ... and ddq_ref [rad/s^2].
  void Evaluate(double t, Eigen::VectorXd& q_ref, Eigen::VectorXd& dq_ref, Eigen::VectorXd& ddq_ref) const;

 private:
  struct Entry {
    int joint;
    config::JointReference reference;
    double offset;
  };
  std::vector<Entry> entries_;
  Eigen::VectorXd home_;
  mutable Eigen::VectorXd ddq_scratch_;  // for the two-output Evaluate
};

}  // namespace forcesim::scenarios::session