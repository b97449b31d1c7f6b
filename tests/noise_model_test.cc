// The seeded noise model: statistics match the settings, identical seeds give identical
// streams, quantisation and saturation behave as a 16-bit converter.
#include "sim/noise_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace forcesim::sim {
namespace {

SensorFrame ZeroFrame(int num_ft, int num_joints) {
  SensorFrame f;
  f.ft.assign(num_ft, Wrench{});
  f.joint_positions = Eigen::VectorXd::Zero(num_joints);
  return f;
}

struct Stats {
  double mean = 0, m2 = 0;
  int n = 0;
  void Add(double x) {
    ++n;
    const double delta = x - mean;
    mean += delta / n;
    m2 += delta * (x - mean);
  }
  double sigma() const { return std::sqrt(m2 / (n - 1)); }
};

TEST(NoiseModel, IdealSettingsChangeNothing) {
  NoiseModel noise(SensorNoiseSettings::Ideal());
  SensorFrame f = ZeroFrame(4, 32);
  f.ft[2].force << 1.25, -3.5, 41.153;
  f.imu.linear_acceleration << 0.1, 0.2, 9.81;
  f.joint_positions(5) = 0.123456789;
  const SensorFrame before = f;
  noise.Corrupt(f);
  EXPECT_EQ(f.ft[2].force, before.ft[2].force);
  EXPECT_EQ(f.imu.linear_acceleration, before.imu.linear_acceleration);
  EXPECT_EQ(f.joint_positions, before.joint_positions);
}

TEST(NoiseModel, MeanAndSigmaMatchSettings) {
  SensorNoiseSettings s;
  s.ft.force.sigma = 0.3;
  s.ft.force.offset << 0.5, -0.25, 1.0;
  s.ft.torque.sigma = 0.01;
  s.imu.angular_velocity.sigma = 0.028;
  s.imu.linear_acceleration.sigma = 0.06;
  s.imu.linear_acceleration.offset << 0, 0, 0.02;
  s.encoders.sigma = 1e-3;
  s.seed = 42;
  NoiseModel noise(s);
  constexpr int kSamples = 20000;
  Stats fx, fy, fz, tz, wy, az, q0;
  for (int i = 0; i < kSamples; ++i) {
    SensorFrame f = ZeroFrame(4, 32);
    noise.Corrupt(f);
    fx.Add(f.ft[1].force.x());
    fy.Add(f.ft[1].force.y());
    fz.Add(f.ft[1].force.z());
    tz.Add(f.ft[3].torque.z());
    wy.Add(f.imu.angular_velocity.y());
    az.Add(f.imu.linear_acceleration.z());
    q0.Add(f.joint_positions(0));
  }
  // Sample mean error ~ sigma / sqrt(N) (0.7 %); sample sigma error ~ sigma / sqrt(2N) (0.5 %):
  // bounds at about 5 standard errors.
  const double mean_tol = 5 / std::sqrt(kSamples);
  const double sigma_tol = 5 / std::sqrt(2.0 * kSamples);
  EXPECT_NEAR(fx.mean, 0.5, 0.3 * mean_tol);
  EXPECT_NEAR(fy.mean, -0.25, 0.3 * mean_tol);
  EXPECT_NEAR(fz.mean, 1.0, 0.3 * mean_tol);
  EXPECT_NEAR(fx.sigma(), 0.3, 0.3 * sigma_tol);
  EXPECT_NEAR(fz.sigma(), 0.3, 0.3 * sigma_tol);
  EXPECT_NEAR(tz.sigma(), 0.01, 0.01 * sigma_tol);
  EXPECT_NEAR(wy.sigma(), 0.028, 0.028 * sigma_tol);
  EXPECT_NEAR(az.mean, 0.02, 0.06 * mean_tol);
  EXPECT_NEAR(az.sigma(), 0.06, 0.06 * sigma_tol);
  EXPECT_NEAR(q0.sigma(), 1e-3, 1e-3 * sigma_tol);
}

TEST(NoiseModel, SameSeedSameStreamOtherSeedOtherStream) {
  SensorNoiseSettings s = SensorNoiseSettings::Realistic();
  s.seed = 7;
  NoiseModel a(s), b(s);
  s.seed = 8;
  NoiseModel c(s);
  bool any_difference_to_c = false;
  for (int i = 0; i < 100; ++i) {
    SensorFrame fa = ZeroFrame(4, 32), fb = ZeroFrame(4, 32), fc = ZeroFrame(4, 32);
    a.Corrupt(fa);
    b.Corrupt(fb);
    c.Corrupt(fc);
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(fa.ft[k].force, fb.ft[k].force);
      EXPECT_EQ(fa.ft[k].torque, fb.ft[k].torque);
      any_difference_to_c |= fa.ft[k].force != fc.ft[k].force;
    }
    EXPECT_EQ(fa.imu.angular_velocity, fb.imu.angular_velocity);
  }
  EXPECT_TRUE(any_difference_to_c);
  // Reset restarts the stream
  SensorFrame first = ZeroFrame(4, 32), again = ZeroFrame(4, 32);
  a.Reset();
  a.Corrupt(first);
  a.Reset();
  a.Corrupt(again);
  EXPECT_EQ(first.ft[0].force, again.ft[0].force);
}

TEST(NoiseModel, SixteenBitConverterQuantisesAndSaturates) {
  SensorNoiseSettings s;
  s.ft.bits = 16;
  s.ft.force_full_scale = 100;
  s.ft.torque_full_scale = 10;
  s.encoders.ticks_per_revolution = 4096;
  NoiseModel noise(s);
  SensorFrame f = ZeroFrame(1, 1);
  f.ft[0].force << 1.0, 250.0, -250.0;
  f.ft[0].torque << 0.001, 0, 0;
  f.joint_positions(0) = 0.5;
  noise.Corrupt(f);
  const double force_quantum = 200.0 / 65536;  // 2 * full scale / 2^16
  EXPECT_NEAR(std::remainder(f.ft[0].force.x(), force_quantum), 0, 1e-12);
  EXPECT_NEAR(f.ft[0].force.x(), 1.0, force_quantum / 2);
  EXPECT_EQ(f.ft[0].force.y(), 100.0);
  EXPECT_EQ(f.ft[0].force.z(), -100.0);
  EXPECT_NEAR(f.ft[0].torque.x(), std::round(0.001 / (20.0 / 65536)) * (20.0 / 65536), 1e-15);
  const double tick = 2 * M_PI / 4096;
  EXPECT_NEAR(f.joint_positions(0), std::round(0.5 / tick) * tick, 1e-15);
  EXPECT_LE(std::abs(f.joint_positions(0) - 0.5), tick / 2);
}

TEST(NoiseModel, ImuWithoutAngularAccelerationReadsZero) {
  SensorNoiseSettings s;
  s.imu.provides_angular_acceleration = false;
  NoiseModel noise(s);
  SensorFrame f = ZeroFrame(0, 0);
  f.imu.angular_acceleration << 1, 2, 3;
  noise.Corrupt(f);
  EXPECT_EQ(f.imu.angular_acceleration, Eigen::Vector3d::Zero());
  EXPECT_FALSE(f.imu.has_angular_acceleration);
}

// The thesis-era position sensors: joint encoders in steps of 2 pi / 4096 (thesis Table 5.1:
// gamma = 651.9 ticks/rad) and motor hall encoders in steps of 2 pi / 48.
TEST(NoiseModel, Icub2010QuantisesJointsAt4096AndMotorsAt48TicksPerTurn) {
  const SensorNoiseSettings s = SensorNoiseSettings::Icub2010();
  EXPECT_EQ(s.encoders.ticks_per_revolution, 4096);
  EXPECT_NEAR(s.encoders.ticks_per_revolution / (2 * M_PI), 651.9, 0.05);
  NoiseModel noise(s);
  SensorFrame frame;
  frame.ft.assign(4, Wrench{});
  frame.joint_positions = Eigen::VectorXd::LinSpaced(7, -1.3, 0.9);
  frame.motor_positions = Eigen::VectorXd::LinSpaced(5, -40.0, 33.0);
  const Eigen::VectorXd q = frame.joint_positions, theta = frame.motor_positions;
  noise.Corrupt(frame);
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    EXPECT_LE(std::abs(frame.joint_positions(k) - q(k)), M_PI / 4096 + 1e-12);
    EXPECT_NEAR(std::remainder(frame.joint_positions(k), 2 * M_PI / 4096), 0, 1e-12);
  }
  for (Eigen::Index k = 0; k < theta.size(); ++k) {
    EXPECT_LE(std::abs(frame.motor_positions(k) - theta(k)), M_PI / 48 + 1e-12);
    EXPECT_NEAR(std::remainder(frame.motor_positions(k), 2 * M_PI / 48), 0, 1e-9);
  }
}

}  // namespace
}  // namespace forcesim::sim
