// The seeded noise model: statistics match the settings, identical seeds give identical
// streams, quantisation and saturation behave as a 16-bit converter.
#include "sim/noise_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace forcesim::sim {
namespace {

sensors::SensorFrame ZeroFrame(int num_ft, int num_joints) {
  sensors::SensorFrame f;
  f.ft.assign(num_ft, spatial::Wrench{});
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
  sensors::SensorFrame f = ZeroFrame(4, 32);
  f.ft[2].force << 1.25, -3.5, 41.153;
  f.imu.linear_acceleration << 0.1, 0.2, 9.81;
  f.joint_positions(5) = 0.123456789;
  const sensors::SensorFrame before = f;
  noise.Corrupt(f);
  EXPECT_EQ(f.ft[2].force, before.ft[2].force);
  EXPECT_EQ(f.imu.linear_acceleration, before.imu.linear_acceleration);
  EXPECT_EQ(f.joint_positions, before.joint_positions);
}

TEST(NoiseModel, MeanAndSigmaMatchSettings) {
  SensorNoiseSettings s;
  s.ft.force.sigma.setConstant(0.3);
  s.ft.force.offset << 0.5, -0.25, 1.0;
  s.ft.torque.sigma.setConstant(0.01);
  s.imu.angular_velocity.sigma.setConstant(0.028);
  s.imu.linear_acceleration.sigma.setConstant(0.06);
  s.imu.linear_acceleration.offset << 0, 0, 0.02;
  s.encoders.sigma = 1e-3;
  s.seed = 42;
  NoiseModel noise(s);
  constexpr int kSamples = 20000;
  Stats fx, fy, fz, tz, wy, az, q0;
  for (int i = 0; i < kSamples; ++i) {
    sensors::SensorFrame f = ZeroFrame(4, 32);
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
    sensors::SensorFrame fa = ZeroFrame(4, 32), fb = ZeroFrame(4, 32), fc = ZeroFrame(4, 32);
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
  sensors::SensorFrame first = ZeroFrame(4, 32), again = ZeroFrame(4, 32);
  a.Reset();
  a.Corrupt(first);
  a.Reset();
  a.Corrupt(again);
  EXPECT_EQ(first.ft[0].force, again.ft[0].force);
}

TEST(NoiseModel, SixteenBitConverterQuantisesAndSaturates) {
  SensorNoiseSettings s;
  s.ft.bits = 16;
  s.ft.force_full_scale.setConstant(100);
  s.ft.torque_full_scale.setConstant(10);
  s.encoders.ticks_per_revolution = 4096;
  NoiseModel noise(s);
  sensors::SensorFrame f = ZeroFrame(1, 1);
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
  sensors::SensorFrame f = ZeroFrame(0, 0);
  f.imu.angular_acceleration << 1, 2, 3;
  noise.Corrupt(f);
  EXPECT_EQ(f.imu.angular_acceleration, Eigen::Vector3d::Zero());
  EXPECT_FALSE(f.imu.has_angular_acceleration);
}

// The thesis-era position sensors: joint encoders in steps of 2 pi / 4096 (thesis Table 5.1:
// gamma = 651.9 ticks/rad) and motor hall encoders in steps of 2 pi / 48.
TEST(NoiseModel, RealisticQuantisesJointsAt4096AndMotorsAt48TicksPerTurn) {
  const SensorNoiseSettings s = SensorNoiseSettings::Realistic();
  EXPECT_EQ(s.encoders.ticks_per_revolution, 4096);
  EXPECT_NEAR(s.encoders.ticks_per_revolution / (2 * M_PI), 651.9, 0.05);
  NoiseModel noise(s);
  sensors::SensorFrame frame;
  frame.ft.assign(4, spatial::Wrench{});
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

// The strain board's converter per axis: full scale 1500 1500 2000 N, 35 35 25 N m in 2^15
// quanta each (value = (raw - 0x8000) full_scale / 0x8000).
TEST(NoiseModel, RealisticForceTorqueQuantisesEachAxisOnItsOwnFullScale) {
  SensorNoiseSettings s = SensorNoiseSettings::Realistic();
  s.ft.force.sigma.setZero();
  s.ft.torque.sigma.setZero();
  s.ft.force.offset_sigma.setZero();
  s.ft.torque.offset_sigma.setZero();
  s.ft.force.drift_rate_sigma.setZero();
  s.ft.torque.drift_rate_sigma.setZero();
  NoiseModel noise(s);
  sensors::SensorFrame f = ZeroFrame(1, 0);
  f.ft[0].force << 0.3, 0.3, 3000;
  f.ft[0].torque << 0.01, 0.01, 0.01;
  noise.Corrupt(f);
  EXPECT_NEAR(f.ft[0].force.x(), std::round(0.3 / (1500.0 / 32768)) * 1500.0 / 32768, 1e-12);
  EXPECT_EQ(f.ft[0].force.z(), 2000.0);  // saturated
  EXPECT_NEAR(f.ft[0].torque.x(), std::round(0.01 / (35.0 / 32768)) * 35.0 / 32768, 1e-12);
  EXPECT_NEAR(f.ft[0].torque.z(), std::round(0.01 / (25.0 / 32768)) * 25.0 / 32768, 1e-12);
}

// Start-up offsets: one draw per sensor and axis per run, constant through the run but for the
// drift, reproducible from the seed, of the stated sigma over many runs; the sample noise is the
// same stream with or without them.
TEST(NoiseModel, StartUpOffsetsAreDrawnPerSensorPerRunWithTheirSigma) {
  SensorNoiseSettings s;
  s.ft.force.offset_sigma << 5, 5, 2;
  s.ft.force.drift_rate_sigma.setConstant(0.01);
  Stats offset_x, offset_z, drift;
  for (uint64_t seed = 1; seed <= 500; ++seed) {
    s.seed = seed;
    NoiseModel noise(s);
    sensors::SensorFrame first = ZeroFrame(4, 0);
    noise.Corrupt(first);
    sensors::SensorFrame later = ZeroFrame(4, 0);
    later.time = 10.0;
    noise.Corrupt(later);
    for (int k = 0; k < 4; ++k) {
      offset_x.Add(first.ft[k].force.x());
      offset_z.Add(first.ft[k].force.z());
      drift.Add((later.ft[k].force.y() - first.ft[k].force.y()) / 10.0);
    }
    EXPECT_NE(first.ft[0].force.x(), first.ft[1].force.x());  // each sensor its own
    NoiseModel again(s);
    sensors::SensorFrame replay = ZeroFrame(4, 0);
    again.Corrupt(replay);
    EXPECT_EQ(replay.ft[2].force, first.ft[2].force);
  }
  // 2000 draws: sigma within 5 standard errors (1.6 %)
  const double tol = 5 / std::sqrt(2.0 * 2000);
  EXPECT_NEAR(offset_x.sigma(), 5.0, 5.0 * tol);
  EXPECT_NEAR(offset_z.sigma(), 2.0, 2.0 * tol);
  EXPECT_NEAR(drift.sigma(), 0.01, 0.01 * tol);
  EXPECT_NEAR(offset_x.mean, 0, 5.0 * 5 / std::sqrt(2000.0));
  // the sample noise does not depend on the offsets
  SensorNoiseSettings with = SensorNoiseSettings::Realistic(), without = with;
  without.ft.force.offset_sigma.setZero();
  without.ft.force.drift_rate_sigma.setZero();
  NoiseModel a(with), b(without);
  sensors::SensorFrame fa = ZeroFrame(4, 0), fb = ZeroFrame(4, 0);
  a.Corrupt(fa);
  b.Corrupt(fb);
  sensors::SensorFrame ga = ZeroFrame(4, 0), gb = ZeroFrame(4, 0);
  ga.time = gb.time = 1e-3;
  a.Corrupt(ga);
  b.Corrupt(gb);
  const Eigen::Vector3d noise_a = ga.ft[0].force - fa.ft[0].force, noise_b = gb.ft[0].force - fb.ft[0].force;
  EXPECT_LT((noise_a - noise_b).norm(), 1e-9 + 2 * 1500.0 / 32768);  // up to the quantum and the drift
}

// The MTx chain: a first-order low-pass of its bandwidth, then a new output every 10 ms held in
// between; the output noise is the white noise's through the filter, sigma_w sqrt(a / (2 - a))
// with a = 1 - exp(-2 pi f h).
TEST(NoiseModel, RealisticImuIsBandLimitedAndSampledAt100Hz) {
  SensorNoiseSettings s = SensorNoiseSettings::Realistic();
  s.imu.angular_velocity.offset_sigma.setZero();
  s.imu.linear_acceleration.offset_sigma.setZero();
  NoiseModel noise(s);
  Stats gyro, accelerometer;
  int changes = 0;
  Eigen::Vector3d previous = Eigen::Vector3d::Constant(1e9);
  constexpr int kTicks = 200000;
  for (int t = 0; t < kTicks; ++t) {
    sensors::SensorFrame f = ZeroFrame(0, 0);
    f.time = t * 1e-3;
    noise.Corrupt(f);
    if (f.imu.angular_velocity != previous) {
      ++changes;
      gyro.Add(f.imu.angular_velocity.x());
      accelerometer.Add(f.imu.linear_acceleration.z());
    }
    previous = f.imu.angular_velocity;
  }
  EXPECT_NEAR(changes, kTicks / 10, 1);  // 100 Hz
  auto filtered = [](double white, double bandwidth) {
    const double a = 1 - std::exp(-2 * M_PI * bandwidth * 1e-3);
    return white * std::sqrt(a / (2 - a));
  };
  const double tol = 5 / std::sqrt(2.0 * changes);
  const double gyro_expected = filtered(s.imu.angular_velocity.sigma.x(), 40);
  const double accelerometer_expected = filtered(s.imu.linear_acceleration.sigma.z(), 30);
  EXPECT_NEAR(gyro.sigma(), gyro_expected, gyro_expected * tol);
  EXPECT_NEAR(accelerometer.sigma(), accelerometer_expected, accelerometer_expected * tol);
  // the datasheet's densities over the first-order filter's noise bandwidth (pi/2 f): 0.1 deg/s
  // and 0.002 m/s^2 per sqrt(Hz)
  EXPECT_NEAR(gyro_expected, 0.1 * M_PI / 180 * std::sqrt(M_PI / 2 * 40), 0.05 * gyro_expected);
  EXPECT_NEAR(accelerometer_expected, 0.002 * std::sqrt(M_PI / 2 * 30), 0.05 * accelerometer_expected);

  // noise-free step: the held output follows 1 - exp(-2 pi f t) at the 10 ms output instants
  SensorNoiseSettings quiet;
  quiet.imu.gyro_bandwidth = 40;
  quiet.imu.output_rate = 100;
  NoiseModel step(quiet);
  for (int t = 0; t <= 30; ++t) {
    sensors::SensorFrame f = ZeroFrame(0, 0);
    f.time = t * 1e-3;
    if (t > 0) f.imu.angular_velocity.x() = 1.0;
    step.Corrupt(f);
    const int last_output = (t / 10) * 10;  // ms
    const double expected = last_output == 0 ? 0 : 1 - std::exp(-2 * M_PI * 40 * last_output * 1e-3);
    EXPECT_NEAR(f.imu.angular_velocity.x(), expected, 1e-12) << t << " ms";
  }
}

}  // namespace
}  // namespace forcesim::sim
