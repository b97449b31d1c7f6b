// The joint velocity as iCub's motor boards compute their derivative: the mean of the last N
// backward differences of the encoder readings, (q_k - q_{k-N}) / (N dt) (N = 10 on the brushless
// boards, icub-firmware motorControllerDsp56f807 pid.c), per joint. Allocation-free per sample.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace forcesim::board {

class BoardDerivative {
 public:
  // samples: N per joint (whole numbers >= 1); period: the sampling period [s].
  BoardDerivative(const Eigen::VectorXi& samples, double period);
  void Reset();
  // Pushes this period's readings q (one per joint) and returns the velocities [rad/s]; fewer
  // than N + 1 readings so far use what there is (0 for the first).
  const Eigen::VectorXd& Update(const Eigen::VectorXd& q);
  // The same for the joints `joints` of a longer reading (e.g. the robot's encoders): entry k of
  // the result is joint joints[k].
  const Eigen::VectorXd& Update(const Eigen::VectorXd& q, const std::vector<int>& joints);

 private:
  Eigen::VectorXi samples_;
  double period_;
  Eigen::MatrixXd past_;  // ring buffer, rows = readings, one column per joint
  int newest_ = -1, filled_ = 0;
  Eigen::VectorXd velocity_, selected_;
};

}  // namespace forcesim::board