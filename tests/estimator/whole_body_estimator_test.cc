// The per-tick pipeline: the gyro's derivative when the IMU has no angular-acceleration output
// (a known signal with noise: error and lag reported), and the input checks: a flagged sensor's
// sub-graphs NaN and every other as before, encoders and the IMU held at their last valid value.
#include "estimator/whole_body_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "tests/support/icub.h"

namespace forcesim::estimator {
namespace {

const std::string kUrdf = std::string(FORCESIM_MODELS_DIR) + "/icub_urdf/icub.urdf";

EogModel IcubModel() {
  return EogModel(LoadRobotDescription(kUrdf), test_support::IcubEstimatorOptions(false, Eigen::Vector3d(0, 0, -9.81)));
}

// omega_y(t) = A sin(2 pi f t) + noise; the pipeline's angular acceleration against A w cos(w t).
TEST(WholeBodyEstimator, GyroIsDifferentiatedWhenTheImuHasNoAngularAcceleration) {
  const EogModel model = IcubModel();
  constexpr double kSigma = 0.0055, kAmplitude = 0.5, kFrequency = 1.0, kDt = 1e-3;
  WholeBodyEstimator estimator(model, EstimatorSettings::ForSensors(0, 0, false, kSigma));
  ASSERT_TRUE(estimator.settings().differentiate_imu_angular_velocity);
  std::mt19937_64 rng(12);
  std::normal_distribution<double> noise(0, kSigma);
  const double w = 2 * M_PI * kFrequency;
  std::vector<double> truth, estimate;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * kDt;
    estimator.input().imu_angular_velocity << 0, kAmplitude * std::sin(w * t) + noise(rng), 0;
    estimator.input().imu_linear_acceleration << 0, 0, 9.81;
    estimator.UpdateWithExactDerivatives();  // joints still; only the IMU moves
    truth.push_back(kAmplitude * w * std::cos(w * t));
    estimate.push_back(estimator.measurements().imu_angular_acceleration.y());
  }
  // error and lag after the first second
  auto rms = [&](int shift) {
    double sum = 0;
    int n = 0;
    for (size_t k = 1000; k < truth.size(); ++k, ++n) sum += std::pow(estimate[k] - truth[k - shift], 2);
    return std::sqrt(sum / n);
  };
  int lag = 0;
  for (int s = 1; s <= 30; ++s)
    if (rms(s) < rms(lag)) lag = s;
  std::cout << "gyro derivative: rms error " << rms(0) << " rad/s^2, lag " << lag << " ms, rms at that lag " << rms(lag)
            << " rad/s^2 (signal amplitude " << kAmplitude * w << ")\n";
  // Noise bound of a 16-sample least-squares slope: sigma sqrt(12 / (n (n^2 - 1))) / dt = 0.30
  // rad/s^2 for n = 16; the lag of a full window is (n - 1) / 2 = 7.5 samples.
  const double noise_bound = kSigma * std::sqrt(12.0 / (16 * 255)) / kDt;
  EXPECT_LT(rms(lag), 1.3 * noise_bound);
  EXPECT_GE(lag, 5);
  EXPECT_LE(lag, 9);
  EXPECT_LT(rms(0), 0.15 * kAmplitude * w);  // lag included, well below the signal
  EXPECT_EQ(estimator.measurements().imu_angular_acceleration.x(), 0.0);
}

// A random state and random F/T readings (the oracle path: no differentiator history).
void FillRandom(const EogModel& model, EogMeasurements& in, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int j = 0; j < model.num_joints(); ++j) in.q(j) = 0.5 * u(rng), in.dq(j) = u(rng), in.ddq(j) = u(rng);
  in.imu_angular_velocity << u(rng), u(rng), u(rng);
  in.imu_angular_acceleration << u(rng), u(rng), u(rng);
  in.imu_linear_acceleration << u(rng), u(rng), 9.81 + u(rng);
  for (auto& w : in.ft) w.force << 20 * u(rng), 20 * u(rng), 20 * u(rng), w.torque << u(rng), u(rng), u(rng);
}

int SubgraphOfJoint(const EogModel& model, int joint) {
  return model.nodes()[model.edges()[model.joint_edges()[joint]].child_node].subgraph;
}

// One F/T sensor not finite, or at its full scale: it is flagged; the two sub-graphs it bounds
// come out NaN (external wrench, joint torques); every other sub-graph's estimate is the clean
// estimator's to the bit.
TEST(WholeBodyEstimator, AFlaggedSensorLeavesEveryOtherSubgraphAsItWas) {
  const EogModel model = IcubModel();
  const int sensor = model.FindForceTorqueSensor("l_arm_ft");
  const EogForceTorqueSensor& s = model.ft_sensors()[sensor];
  EstimatorSettings settings;
  settings.ft_full_scale.assign(model.ft_sensors().size(), spatial::Wrench{});
  settings.ft_full_scale[sensor].force << 100, 100, 100;
  for (const char* fault : {"nan", "saturated"}) {
    WholeBodyEstimator clean(model, settings), faulty(model, settings);
    FillRandom(model, clean.input(), 7);
    FillRandom(model, faulty.input(), 7);
    if (std::string(fault) == "nan")
      faulty.input().ft[sensor].torque.y() = std::nan("");
    else
      faulty.input().ft[sensor].force.z() = -100;  // at the full scale
    clean.UpdateWithExactDerivatives();
    faulty.UpdateWithExactDerivatives();
    EXPECT_EQ(faulty.data().input_flags.ft[sensor],
              std::string(fault) == "nan" ? InputFlag::kNotFinite : InputFlag::kSaturated);
    EXPECT_EQ(clean.data().input_flags.ft[sensor], InputFlag::kValid);
    for (int g = 0; g < static_cast<int>(model.subgraphs().size()); ++g) {
      const spatial::Wrench& a = clean.data().subgraphs[g].wrench_at_point_in_link;
      const spatial::Wrench& b = faulty.data().subgraphs[g].wrench_at_point_in_link;
      if (g == s.parent_subgraph || g == s.child_subgraph) {
        EXPECT_TRUE(b.force.array().isNaN().all()) << fault << ", sub-graph " << g;
      } else {
        EXPECT_EQ(a.force, b.force) << fault << ", sub-graph " << g;
        EXPECT_EQ(a.torque, b.torque) << fault << ", sub-graph " << g;
      }
    }
    int nan_joints = 0;
    for (int j = 0; j < model.num_joints(); ++j) {
      const int g = SubgraphOfJoint(model, j);
      if (g == s.parent_subgraph || g == s.child_subgraph) {
        nan_joints += std::isnan(faulty.data().joint_torques(j));
      } else {
        EXPECT_EQ(faulty.data().joint_torques(j), clean.data().joint_torques(j)) << model.joint_names()[j];
      }
    }
    EXPECT_GT(nan_joints, 3) << fault;  // the arm's and the torso's
  }
  // just inside the full scale: valid
  WholeBodyEstimator inside(model, settings);
  FillRandom(model, inside.input(), 7);
  inside.input().ft[sensor].force.z() = 99.999;
  inside.UpdateWithExactDerivatives();
  EXPECT_EQ(inside.data().input_flags.ft[sensor], InputFlag::kValid);
  EXPECT_TRUE(std::isfinite(inside.data().joint_torques(model.FindJoint("l_elbow"))));
}

// Every channel sampled at `sampled_at`, the update at `now` [s].
void Stamp(EogMeasurements& in, double now, double sampled_at) {
  in.time = now;
  std::fill(in.ft_sampled_at.begin(), in.ft_sampled_at.end(), sampled_at);
  in.imu_sampled_at = sampled_at;
  in.q_sampled_at.setConstant(sampled_at);
}

// A channel sampled longer ago than the maximum age is stale: an F/T sensor's two sub-graphs come
// out NaN, every other is the fresh estimator's to the bit; at the maximum age it is still valid;
// without sample times nothing is checked. A stale encoder holds its last valid angle; a stale IMU
// under a floating base flags everything.
TEST(WholeBodyEstimator, AChannelSampledLongerAgoThanItsMaximumAgeIsStale) {
  const EogModel model = IcubModel();
  const int sensor = model.FindForceTorqueSensor("r_leg_ft");
  const EogForceTorqueSensor& s = model.ft_sensors()[sensor];
  EstimatorSettings settings;
  settings.max_sample_age = 0.01;
  WholeBodyEstimator fresh(model, settings), stale(model, settings), unknown(model, settings), aged(model, settings);
  for (WholeBodyEstimator* e : {&fresh, &stale, &unknown, &aged}) FillRandom(model, e->input(), 11);
  Stamp(fresh.input(), 2.0, 2.0);
  Stamp(stale.input(), 2.0, 2.0);
  stale.input().ft_sampled_at[sensor] = 1.989;  // 11 ms old
  Stamp(aged.input(), 2.0, 2.0);
  aged.input().ft_sampled_at[sensor] = 1.99;    // 10 ms old: at the maximum age, valid
  unknown.input().ft_sampled_at[sensor] = 0.0;  // no update time: not checked
  for (WholeBodyEstimator* e : {&fresh, &stale, &unknown, &aged}) e->UpdateWithExactDerivatives();
  EXPECT_EQ(stale.data().input_flags.ft[sensor], InputFlag::kStale);
  EXPECT_EQ(aged.data().input_flags.ft[sensor], InputFlag::kValid);
  EXPECT_EQ(unknown.data().input_flags.ft[sensor], InputFlag::kValid);
  EXPECT_STREQ(InputFlagName(InputFlag::kStale), "stale");
  for (int g = 0; g < static_cast<int>(model.subgraphs().size()); ++g) {
    const spatial::Wrench& a = fresh.data().subgraphs[g].wrench_at_point_in_link;
    const spatial::Wrench& b = stale.data().subgraphs[g].wrench_at_point_in_link;
    if (g == s.parent_subgraph || g == s.child_subgraph) {
      EXPECT_TRUE(b.force.array().isNaN().all()) << "sub-graph " << g;
    } else {
      EXPECT_EQ(a.force, b.force) << "sub-graph " << g;
      EXPECT_EQ(a.torque, b.torque) << "sub-graph " << g;
    }
    EXPECT_EQ(aged.data().subgraphs[g].wrench_at_point_in_link.force, a.force) << "sub-graph " << g;
  }

  // an encoder: its last valid angle held
  const int elbow = model.FindJoint("r_elbow");
  const double last_elbow = fresh.input().q(elbow);
  WholeBodyEstimator reference(model, settings);
  FillRandom(model, fresh.input(), 12);
  FillRandom(model, reference.input(), 12);
  Stamp(fresh.input(), 2.01, 2.01);
  fresh.input().q_sampled_at(elbow) = 1.99;  // 20 ms old
  fresh.input().q(elbow) += 0.3;             // what a stale frame would not carry
  reference.input().q(elbow) = last_elbow;
  fresh.UpdateWithExactDerivatives();
  reference.UpdateWithExactDerivatives();
  EXPECT_EQ(fresh.data().input_flags.joints[elbow], InputFlag::kStale);
  EXPECT_EQ(fresh.measurements().q(elbow), last_elbow);
  EXPECT_EQ(fresh.data().joint_torques, reference.data().joint_torques);

  // the IMU, as the kinematic source
  Stamp(fresh.input(), 2.02, 2.02);
  fresh.input().imu_sampled_at = 2.0;
  fresh.UpdateWithExactDerivatives();
  EXPECT_EQ(fresh.data().input_flags.imu, InputFlag::kStale);
  EXPECT_TRUE(fresh.data().input_flags.all_flagged);
  EXPECT_TRUE(fresh.data().joint_torques.array().isNaN().all());
}

// An encoder not finite holds its last valid angle (flagged); the IMU not finite holds its last
// reading, and with the IMU as the kinematic source makes every estimate NaN; on a fixed base
// it is flagged and nothing else. A skin point not finite is still an error naming it.
TEST(WholeBodyEstimator, EncodersAndTheImuHoldTheirLastValidValue) {
  const EogModel model = IcubModel();
  WholeBodyEstimator held(model, EstimatorSettings{}), reference(model, EstimatorSettings{});
  FillRandom(model, held.input(), 3);
  held.UpdateWithExactDerivatives();
  const double last_elbow = held.input().q(model.FindJoint("l_elbow"));
  FillRandom(model, held.input(), 4);
  FillRandom(model, reference.input(), 4);
  held.input().q(model.FindJoint("l_elbow")) = std::nan("");
  reference.input().q(model.FindJoint("l_elbow")) = last_elbow;
  held.UpdateWithExactDerivatives();
  reference.UpdateWithExactDerivatives();
  EXPECT_EQ(held.data().input_flags.joints[model.FindJoint("l_elbow")], InputFlag::kNotFinite);
  EXPECT_EQ(held.data().joint_torques, reference.data().joint_torques);

  held.input().imu_linear_acceleration.z() = std::nan("");
  held.UpdateWithExactDerivatives();
  EXPECT_EQ(held.data().input_flags.imu, InputFlag::kNotFinite);
  EXPECT_TRUE(held.data().input_flags.all_flagged);
  EXPECT_TRUE(held.data().joint_torques.array().isNaN().all());
  EXPECT_TRUE(held.measurements().imu_linear_acceleration.allFinite());  // the last valid one

  const EogModel fixed(LoadRobotDescription(kUrdf),
                       test_support::IcubEstimatorOptions(true, Eigen::Vector3d(0, 0, -9.81)));
  WholeBodyEstimator on_pole(fixed, EstimatorSettings{});
  FillRandom(fixed, on_pole.input(), 5);
  on_pole.input().imu_angular_velocity.x() = INFINITY;
  on_pole.UpdateWithExactDerivatives();
  EXPECT_EQ(on_pole.data().input_flags.imu, InputFlag::kNotFinite);
  EXPECT_FALSE(on_pole.data().input_flags.all_flagged);
  EXPECT_TRUE(on_pole.data().joint_torques.allFinite());

  held.input().imu_linear_acceleration.z() = 9.81;
  held.input().contacts = {{model.FindLink("l_hand"), Eigen::Vector3d(std::nan(""), 0, 0)}};
  try {
    held.UpdateWithExactDerivatives();
    ADD_FAILURE() << "a non-finite skin point was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("skin contact point"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace forcesim::estimator
