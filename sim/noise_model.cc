#include "sim/noise_model.h"

#include <algorithm>
#include <cmath>

namespace forcesim::sim {

double Quantize(double x, double quantum) { return quantum > 0 ? std::round(x / quantum) * quantum : x; }

namespace {
constexpr double kDegree = M_PI / 180;
// White noise per sample at the simulator's 1 kHz for a noise density [u/sqrt(Hz)]: the
// density over the 500 Hz Nyquist band.
double WhiteSigmaForDensity(double density) { return density * std::sqrt(500.0); }
}  // namespace

// Sources per figure: scenarios/README.md, "The thesis' hardware".
SensorNoiseSettings SensorNoiseSettings::Realistic() {
  SensorNoiseSettings s;
  // Strain-board F/T: AD7685 16-bit at 1 kHz (thesis Sect. 2.1.2); full scale per axis
  // (IIT's F/T sensor documentation: 1500 1500 2000 N, 35 35 25 N m); noise = the stated
  // effective resolution (0.25 N, 0.005 0.005 0.004 N m). Start-up offsets and drift: no
  // figure exists for the 2010 sensors (assumed, scenarios/README.md).
  s.ft.bits = 16;
  s.ft.force_full_scale << 1500, 1500, 2000;
  s.ft.torque_full_scale << 35, 35, 25;
  s.ft.force.sigma.setConstant(0.25);
  s.ft.torque.sigma << 0.005, 0.005, 0.004;
  s.ft.force.offset_sigma.setConstant(5.0);
  s.ft.torque.offset_sigma.setConstant(0.2);
  s.ft.force.drift_rate_sigma.setConstant(4e-4);  // 0.71 N over a ~30 min warm-up
  s.ft.torque.drift_rate_sigma.setConstant(8e-6);
  // Xsens MTx-28A33G25 (thesis Sect. 2.1, Table 6.1): gyro 0.1 deg/s/sqrt(Hz) at its default
  // +-1200 deg/s range, 40 Hz bandwidth; accelerometer 0.002 m/s^2/sqrt(Hz), 30 Hz; output
  // 100 Hz (the device's default; iCub's driver never changed it); bias 0.5 deg/s and
  // 0.02 m/s^2 per start-up. No angular acceleration: the estimator differentiates the gyro.
  s.imu.angular_velocity.sigma.setConstant(WhiteSigmaForDensity(0.1 * kDegree));
  s.imu.linear_acceleration.sigma.setConstant(WhiteSigmaForDensity(0.002));
  s.imu.angular_velocity.offset_sigma.setConstant(0.5 * kDegree);
  s.imu.linear_acceleration.offset_sigma.setConstant(0.02);
  s.imu.gyro_bandwidth = 40;
  s.imu.accelerometer_bandwidth = 30;
  s.imu.output_rate = 100;
  s.imu.provides_angular_acceleration = false;
  // Joints: absolute hall-effect sensors, 4096 ticks per revolution (thesis Table 5.1
  // gamma = 651.9 ticks/rad; Sect. 5.3 says 4092). Motors: 3 hall sensors, 48 ticks per motor
  // revolution (Sect. 5.3).
  s.encoders.ticks_per_revolution = 4096;
  s.motor_encoders.ticks_per_revolution = 48;
  return s;
}

SensorNoiseSettings SensorNoiseSettings::Fine() {
  SensorNoiseSettings s;
  s.ft.force.sigma.setConstant(0.3);
  s.ft.torque.sigma.setConstant(0.01);
  s.ft.bits = 16;
  s.ft.force_full_scale.setConstant(1500);
  s.ft.torque_full_scale.setConstant(50);
  s.imu.angular_velocity.sigma.setConstant(0.0055);
  s.imu.linear_acceleration.sigma.setConstant(0.011);
  s.imu.provides_angular_acceleration = false;
  s.encoders.ticks_per_revolution = 200000;
  s.motor_encoders.ticks_per_revolution = 48;
  return s;
}

double ImuNoise::GyroOutputSigma(double h) const {
  const double white = angular_velocity.sigma.maxCoeff();
  if (gyro_bandwidth <= 0) return white;
  const double a = 1 - std::exp(-2 * M_PI * gyro_bandwidth * h);
  return white * std::sqrt(a / (2 - a));
}

NoiseModel::NoiseModel(const SensorNoiseSettings& settings) : settings_(settings) { Reset(); }

void NoiseModel::Reset() {
  generator_.seed(settings_.seed);
  offset_generator_.seed(settings_.seed ^ 0x9e3779b97f4a7c15ull);
  normal_.reset();
  drawn_ = false;
  imu_started_ = false;
}

NoiseModel::RandomOffsets NoiseModel::Draw(const VectorChannelNoise& noise) {
  RandomOffsets r;
  if (!noise.random_offsets()) return r;
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < 3; ++i) r.offset(i) = noise.offset_sigma(i) * normal(offset_generator_);
  for (int i = 0; i < 3; ++i) r.drift_rate(i) = noise.drift_rate_sigma(i) * normal(offset_generator_);
  return r;
}

Eigen::Vector3d NoiseModel::Perturb(const Eigen::Vector3d& v, const VectorChannelNoise& noise) {
  Eigen::Vector3d out = v + noise.offset;
  if ((noise.sigma.array() > 0).any())
    for (int i = 0; i < 3; ++i) out(i) += noise.sigma(i) * normal_(generator_);
  return out;
}

void NoiseModel::CorruptEncoders(const EncoderNoise& encoder, Eigen::VectorXd& angles) {
  const double tick = encoder.ticks_per_revolution > 0 ? 2 * M_PI / encoder.ticks_per_revolution : 0;
  for (Eigen::Index i = 0; i < angles.size(); ++i) {
    double angle = angles(i) + encoder.offset;
    if (encoder.sigma > 0) angle += encoder.sigma * normal_(generator_);
    angles(i) = Quantize(angle, tick);
  }
}

void NoiseModel::Corrupt(sensors::SensorFrame& frame) {
  const ForceTorqueNoise& ft = settings_.ft;
  if (!drawn_) {  // once per run, at its first frame
    ft_force_.resize(frame.ft.size());
    ft_torque_.resize(frame.ft.size());
    for (size_t i = 0; i < frame.ft.size(); ++i) {
      ft_force_[i] = Draw(ft.force);
      ft_torque_[i] = Draw(ft.torque);
    }
    gyro_bias_ = Draw(settings_.imu.angular_velocity);
    accelerometer_bias_ = Draw(settings_.imu.linear_acceleration);
    drawn_ = true;
  }
  const double scale = std::ldexp(1.0, ft.bits - 1);  // full scale = 2^(bits - 1) quanta
  for (size_t s = 0; s < frame.ft.size(); ++s) {
    spatial::Wrench& w = frame.ft[s];
    w.force = Perturb(w.force, ft.force) + At(ft_force_[s], frame.time);
    w.torque = Perturb(w.torque, ft.torque) + At(ft_torque_[s], frame.time);
    if (ft.bits > 0) {
      for (int i = 0; i < 3; ++i) {
        const double fs = ft.force_full_scale(i), ts = ft.torque_full_scale(i);
        w.force(i) = std::clamp(Quantize(w.force(i), fs / scale), -fs, fs);
        w.torque(i) = std::clamp(Quantize(w.torque(i), ts / scale), -ts, ts);
      }
    }
  }

  CorruptImu(frame.imu, frame.time);

  // Joint encoders; motor hall encoders and currents (present with the motors only).
  CorruptEncoders(settings_.encoders, frame.joint_positions);
  CorruptEncoders(settings_.motor_encoders, frame.motor_positions);
  if (settings_.motor_current_sigma > 0)
    for (Eigen::Index i = 0; i < frame.motor_currents.size(); ++i)
      frame.motor_currents(i) += settings_.motor_current_sigma * normal_(generator_);
}

spatial::Wrench NoiseModel::ForceTorqueOffset(size_t index, double time) const {
  spatial::Wrench w;
  w.force = settings_.ft.force.offset;
  w.torque = settings_.ft.torque.offset;
  if (drawn_ && index < ft_force_.size()) {
    w.force += At(ft_force_[index], time);
    w.torque += At(ft_torque_[index], time);
  }
  return w;
}

void NoiseModel::CorruptImu(sensors::ImuMeasurement& out, double time) {
  const ImuNoise& imu = settings_.imu;
  const Eigen::Vector3d gyro = Perturb(out.angular_velocity, imu.angular_velocity) + At(gyro_bias_, time);
  const Eigen::Vector3d accelerometer =
      Perturb(out.linear_acceleration, imu.linear_acceleration) + At(accelerometer_bias_, time);
  if (imu.provides_angular_acceleration) {
    out.angular_acceleration = Perturb(out.angular_acceleration, imu.angular_acceleration);
  } else {
    out.angular_acceleration.setZero();
  }
  out.has_angular_acceleration = imu.provides_angular_acceleration;
  if (imu.gyro_bandwidth <= 0 && imu.accelerometer_bandwidth <= 0 && imu.output_rate <= 0) {
    out.angular_velocity = gyro;
    out.linear_acceleration = accelerometer;
    return;
  }
  // The device's chain: first-order low-pass (exact discretisation of 1 / (1 + s / (2 pi f))
  // over the step), then a new output every 1 / output_rate, held in between.
  if (!imu_started_) {
    gyro_filtered_ = gyro_held_ = gyro;
    accelerometer_filtered_ = accelerometer_held_ = accelerometer;
    imu_last_time_ = imu_next_output_ = time;
    imu_started_ = true;
  }
  const double h = time - imu_last_time_;
  imu_last_time_ = time;
  auto low_pass = [h](double bandwidth, const Eigen::Vector3d& in, Eigen::Vector3d& state) {
    if (bandwidth <= 0) {
      state = in;
      return;
    }
    state += (1 - std::exp(-2 * M_PI * bandwidth * h)) * (in - state);
  };
  low_pass(imu.gyro_bandwidth, gyro, gyro_filtered_);
  low_pass(imu.accelerometer_bandwidth, accelerometer, accelerometer_filtered_);
  if (imu.output_rate <= 0 || time >= imu_next_output_ - 1e-9) {
    gyro_held_ = gyro_filtered_;
    accelerometer_held_ = accelerometer_filtered_;
    if (imu.output_rate > 0) imu_next_output_ += 1 / imu.output_rate;
  }
  out.angular_velocity = gyro_held_;
  out.linear_acceleration = accelerometer_held_;
}

}  // namespace forcesim::sim
