// The simulated load-side joint torque sensors: truth plus a seeded start-up offset and white
// noise, against their settings; unknown joints are errors.
#include "sim/joint_torque_sensor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace forcesim::sim {
namespace {

RobotLayout ThreeJoints() {
  RobotLayout layout;
  layout.joint_names = {"a", "b", "c"};
  return layout;
}

TEST(JointTorqueSensors, ReadTheTruthPlusOffsetAndNoise) {
  const RobotLayout layout = ThreeJoints();
  TruthFrame truth;
  truth.joint_torque = Eigen::Vector3d(1.5, -2.0, 0.25);
  JointTorqueSensorSettings settings;
  settings.joints = {"c", "a"};
  settings.sigma = 0.02;
  settings.offset_sigma = 0.1;
  JointTorqueSensors sensors(settings, layout);
  ASSERT_EQ(sensors.joints(), (std::vector<int>{2, 0}));
  constexpr int kSamples = 20000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), sum_sq = Eigen::Vector2d::Zero();
  Eigen::VectorXd reading;
  for (int i = 0; i < kSamples; ++i) {
    sensors.Read(truth, reading);
    ASSERT_EQ(reading.size(), 2);
    const Eigen::Vector2d error(reading(0) - truth.joint_torque(2) - sensors.offsets()(0),
                                reading(1) - truth.joint_torque(0) - sensors.offsets()(1));
    sum += error;
    sum_sq += error.cwiseAbs2();
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(sum(k) / kSamples, 0, 4 * settings.sigma / std::sqrt(kSamples));
    EXPECT_NEAR(std::sqrt(sum_sq(k) / kSamples), settings.sigma, 0.03 * settings.sigma);
  }
  // the offsets: fixed within a run, drawn again by Reset() with the same seed, spread offset_sigma
  const Eigen::VectorXd first = sensors.offsets();
  sensors.Reset();
  EXPECT_EQ(sensors.offsets(), first);
  double spread = 0;
  constexpr int kSeeds = 2000;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    settings.seed = static_cast<uint64_t>(seed);
    spread += JointTorqueSensors(settings, layout).offsets().squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(spread / (2 * kSeeds)), settings.offset_sigma, 0.05 * settings.offset_sigma);
}

TEST(JointTorqueSensors, AnUnknownJointIsNamed) {
  JointTorqueSensorSettings settings;
  settings.joints = {"a", "elbow"};
  try {
    JointTorqueSensors sensors(settings, ThreeJoints());
    ADD_FAILURE() << "expected an error";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("'elbow'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forcesim::sim
