// The installed estimator on the installed iCub URDF, still on its pole: the force each F/T
// sensor reads is the weight of what is beyond it, m_distal g (hand statics), to 1e-9 N.
#include <cmath>
#include <cstdio>

#include "estimator/eog_data.h"
#include "estimator/eog_model.h"
#include "estimator/robot_description.h"
#include "estimator/whole_body_estimator.h"

int main() {
  using namespace forcesim::estimator;
  const RobotDescription robot = LoadRobotDescription(ICUB_URDF);
  EogOptions options;
  options.fixed_base = true;
  options.base_link = "root_link";
  options.gravity_in_base = Eigen::Vector3d(0, 0, -9.81);
  const EogModel model(robot, options);
  WholeBodyEstimator estimator(model, EstimatorSettings{});
  estimator.input().q.setZero();
  estimator.input().dq.setZero();
  estimator.input().ddq.setZero();
  estimator.UpdateWithExactDerivatives();
  int failures = 0;
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    const std::string& name = model.ft_sensors()[i].name;
    const int joint = robot.ft_sensors[robot.FindForceTorqueSensor(name)].joint;
    const double weight = robot.MassBeyond(joint) * 9.81;
    const double read = estimator.data().predicted_ft[i].force.norm();
    std::printf("%-9s predicted |f| %9.6f N, distal weight %9.6f N\n", name.c_str(), read, weight);
    failures += !(std::abs(read - weight) < 1e-9 * weight + 1e-12);
  }
  return failures == 0 && model.ft_sensors().size() == 4 ? 0 : 1;
}
