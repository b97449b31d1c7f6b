// The per-tick pipeline: the gyro's derivative when the IMU has no angular-acceleration output
// (a known signal with noise: error and lag reported), the two input paths kept apart, and
// non-finite inputs named.
#include "estimator/whole_body_estimator.h"

#include <gtest/gtest.h>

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

TEST(WholeBodyEstimator, NonFiniteInputsAreNamed) {
  const EogModel model = IcubModel();
  WholeBodyEstimator estimator(model, EstimatorSettings{});
  auto expect = [&](const std::string& fragment) {
    try {
      estimator.Update();
      ADD_FAILURE() << "expected an error naming " << fragment;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  estimator.input().q(model.FindJoint("l_elbow")) = std::nan("");
  expect("encoder of joint 'l_elbow'");
  estimator.input().q.setZero();
  estimator.input().ft[model.FindForceTorqueSensor("r_leg_ft")].torque.y() = INFINITY;
  expect("F/T sensor 'r_leg_ft'");
  estimator.input().ft[model.FindForceTorqueSensor("r_leg_ft")].torque.setZero();
  estimator.input().imu_linear_acceleration.z() = std::nan("");
  expect("IMU linear acceleration");
}

}  // namespace
}  // namespace forcesim::estimator
