// The F/T readings predicted with contacts on a sensor's distal side only, checked through the
// estimator's own sub-graph equations (an independent path): readings made of that prediction
// for the sensor whose distal side is touched, and the no-contact one for every other, leave
// every untouched sub-graph with no external wrench, and the touched one with the whole robot's
// weight when it stands still.
#include "estimator/ft_prediction.h"

#include <gtest/gtest.h>

#include <random>

#include "estimator/whole_body_estimator.h"
#include "tests/support/icub.h"

namespace forcesim::estimator {
namespace {

int SensorIndex(const EogModel& model, const std::string& name) {
  for (size_t i = 0; i < model.ft_sensors().size(); ++i)
    if (model.ft_sensors()[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no sensor " << name;
  return 0;
}

// One update in a random state (still when `still`), then the readings as described above.
void StandOnTheLeftLeg(const EogModel& model, WholeBodyEstimator& estimator, bool still, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  EogMeasurements& in = estimator.input();
  for (int j = 0; j < model.num_joints(); ++j) {
    in.q(j) = 0.5 * u(rng);
    in.dq(j) = still ? 0 : u(rng);
    in.ddq(j) = still ? 0 : 3 * u(rng);
  }
  in.imu_angular_velocity = still ? Eigen::Vector3d::Zero() : Eigen::Vector3d(u(rng), u(rng), u(rng));
  in.imu_angular_acceleration = still ? Eigen::Vector3d::Zero() : Eigen::Vector3d(u(rng), u(rng), u(rng));
  in.imu_linear_acceleration =
      Eigen::Vector3d(0, 0, 9.81) + (still ? Eigen::Vector3d::Zero() : Eigen::Vector3d(u(rng), u(rng), u(rng)));
  estimator.UpdateWithExactDerivatives();
  DistalContactPrediction distal_contact(model);
  PredictForceTorqueWithDistalContacts(model, estimator.data(), distal_contact);
  const int leg = SensorIndex(model, "l_leg_ft");
  for (size_t i = 0; i < model.ft_sensors().size(); ++i)
    in.ft[i] = static_cast<int>(i) == leg ? distal_contact.predicted_ft[i] : estimator.data().predicted_ft[i];
  estimator.UpdateWithExactDerivatives();
}

TEST(FtPrediction, WithDistalContactsOnlyTheTouchedSubgraphCarriesAWrench) {
  const EogModel model(LoadRobotDescription(test_support::IcubUrdf()), test_support::IcubEstimatorOptions(false));
  WholeBodyEstimator estimator(model, EstimatorSettings{});
  const int touched = model.ft_sensors()[SensorIndex(model, "l_leg_ft")].child_subgraph;
  for (unsigned seed : {1u, 2u, 3u}) {
    StandOnTheLeftLeg(model, estimator, /*still=*/false, seed);
    for (size_t g = 0; g < model.subgraphs().size(); ++g) {
      const spatial::Wrench& w = estimator.data().subgraphs[g].wrench_at_point_in_link;
      if (static_cast<int>(g) == touched) {
        EXPECT_GT(w.force.norm(), 50.0) << "the leg carries the robot";
      } else {
        EXPECT_LT(w.force.norm(), 1e-9) << "sub-graph " << g << ", seed " << seed;
        EXPECT_LT(w.torque.norm(), 1e-9) << "sub-graph " << g << ", seed " << seed;
      }
    }
  }
  // standing still, the touched sub-graph carries the robot's weight
  StandOnTheLeftLeg(model, estimator, /*still=*/true, 4);
  double mass = 0;
  for (const auto& link : LoadRobotDescription(test_support::IcubUrdf()).links) mass += link.mass;
  EXPECT_NEAR(estimator.data().subgraphs[touched].wrench_at_point_in_link.force.norm(), mass * 9.81, 1e-9 * mass);
}

}  // namespace
}  // namespace forcesim::estimator
