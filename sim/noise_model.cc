#include "sim/noise_model.h"

#include <algorithm>
#include <cmath>

namespace forcesim::sim {

double Quantize(double x, double quantum) { return quantum > 0 ? std::round(x / quantum) * quantum : x; }

SensorNoiseSettings SensorNoiseSettings::Realistic() {
  SensorNoiseSettings s;
  // iCub's strain-gauge F/T sensors: 16-bit ADC; noise of a few tenths of a newton.
  s.ft.force.sigma = 0.3;
  s.ft.torque.sigma = 0.01;
  s.ft.bits = 16;
  s.ft.force_full_scale = 1500;
  s.ft.torque_full_scale = 50;
  // Xsens MTx datasheet: gyro noise density 0.05 deg/s/sqrt(Hz) over its 40 Hz bandwidth
  // (0.0055 rad/s), accelerometer 0.002 m/s^2/sqrt(Hz) over 30 Hz (0.011 m/s^2), here white at
  // 1 kHz. No angular acceleration output: the estimator differentiates the gyro.
  s.imu.angular_velocity.sigma = 0.0055;
  s.imu.linear_acceleration.sigma = 0.011;
  s.imu.provides_angular_acceleration = false;
  // Joint positions from motor-side incremental encoders: 500 lines x 4 through a 100:1
  // harmonic drive = 200000 ticks per joint revolution.
  s.encoders.ticks_per_revolution = 200000;
  // Motor hall sensors (with the motors in the loop): 3 sensors, 8 changes, 48 ticks per motor
  // revolution (thesis Sect. 5.3).
  s.motor_encoders.ticks_per_revolution = 48;
  return s;
}

SensorNoiseSettings SensorNoiseSettings::Icub2010() {
  SensorNoiseSettings s = Realistic();
  s.encoders.ticks_per_revolution = 4096;
  s.motor_encoders.ticks_per_revolution = 48;
  return s;
}

NoiseModel::NoiseModel(const SensorNoiseSettings& settings) : settings_(settings), generator_(settings.seed) {}

void NoiseModel::Reset() {
  generator_.seed(settings_.seed);
  normal_.reset();
}

Eigen::Vector3d NoiseModel::Perturb(const Eigen::Vector3d& v, const VectorChannelNoise& noise) {
  Eigen::Vector3d out = v + noise.offset;
  if (noise.sigma > 0)
    for (int i = 0; i < 3; ++i) out(i) += noise.sigma * normal_(generator_);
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

void NoiseModel::Corrupt(SensorFrame& frame) {
  const ForceTorqueNoise& ft = settings_.ft;
  const double force_quantum = ft.bits > 0 ? 2 * ft.force_full_scale / std::ldexp(1.0, ft.bits) : 0;
  const double torque_quantum = ft.bits > 0 ? 2 * ft.torque_full_scale / std::ldexp(1.0, ft.bits) : 0;
  for (Wrench& w : frame.ft) {
    w.force = Perturb(w.force, ft.force);
    w.torque = Perturb(w.torque, ft.torque);
    if (ft.bits > 0) {
      for (int i = 0; i < 3; ++i) {
        w.force(i) = std::clamp(Quantize(w.force(i), force_quantum), -ft.force_full_scale, ft.force_full_scale);
        w.torque(i) = std::clamp(Quantize(w.torque(i), torque_quantum), -ft.torque_full_scale, ft.torque_full_scale);
      }
    }
  }

  const ImuNoise& imu = settings_.imu;
  frame.imu.angular_velocity = Perturb(frame.imu.angular_velocity, imu.angular_velocity);
  frame.imu.linear_acceleration = Perturb(frame.imu.linear_acceleration, imu.linear_acceleration);
  if (imu.provides_angular_acceleration) {
    frame.imu.angular_acceleration = Perturb(frame.imu.angular_acceleration, imu.angular_acceleration);
  } else {
    frame.imu.angular_acceleration.setZero();
  }
  frame.imu.has_angular_acceleration = imu.provides_angular_acceleration;

  // Joint encoders; motor hall encoders and currents (present with the motors only).
  CorruptEncoders(settings_.encoders, frame.joint_positions);
  CorruptEncoders(settings_.motor_encoders, frame.motor_positions);
  if (settings_.motor_current_sigma > 0)
    for (Eigen::Index i = 0; i < frame.motor_currents.size(); ++i)
      frame.motor_currents(i) += settings_.motor_current_sigma * normal_(generator_);
}

}  // namespace forcesim::sim
