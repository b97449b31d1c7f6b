// Seeded sensor imperfections per channel: Gaussian noise, constant offset, quantisation.
// All zero (the default) is the ideal sensor. The same seed gives the same streams.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "sim/sensor_frame.h"

namespace forcesim::sim {

// One three-axis channel. Every field is per axis, in the channel's unit (u).
struct VectorChannelNoise {
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();   // white noise, per sample [u]
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // constant bias [u]
  // Random per sensor, drawn once at every Reset (a separate seeded stream, so the sample noise
  // is the same with or without them): a start-up offset of standard deviation offset_sigma
  // [u], and a drift whose rate has standard deviation drift_rate_sigma [u/s] (the offset
  // grows linearly with time).
  Eigen::Vector3d offset_sigma = Eigen::Vector3d::Zero();
  Eigen::Vector3d drift_rate_sigma = Eigen::Vector3d::Zero();
  bool random_offsets() const { return (offset_sigma.array() > 0).any() || (drift_rate_sigma.array() > 0).any(); }
};

struct ForceTorqueNoise {
  VectorChannelNoise force;   // [N]
  VectorChannelNoise torque;  // [N m]
  // Converter of `bits` (when > 0): readings are rounded to 2 * full_scale / 2^bits per axis and
  // saturate at +-full_scale (iCub's strain board: value = (raw - 0x8000) full_scale / 0x8000).
  int bits = 0;
  Eigen::Vector3d force_full_scale = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d torque_full_scale = Eigen::Vector3d::Zero();  // [N m]
};

struct ImuNoise {
  VectorChannelNoise angular_velocity;        // [rad/s]
  VectorChannelNoise linear_acceleration;     // [m/s^2]
  VectorChannelNoise angular_acceleration;    // [rad/s^2]
  bool provides_angular_acceleration = true;  // an Xsens MTx does not; then it reads 0
  // The device's own signal chain, applied to signal plus noise: a first-order low-pass of
  // this bandwidth [Hz] (0: none), then a new output every 1 / output_rate s, held between
  // outputs (0: every tick).
  double gyro_bandwidth = 0;
  double accelerometer_bandwidth = 0;
  double output_rate = 0;  // [Hz]
  // The gyro's noise at its output, largest over the axes [rad/s]: the white noise through the
  // low-pass, sigma sqrt(a / (2 - a)) with a = 1 - exp(-2 pi f h) at the step h (the estimator's
  // differentiator thresholds follow it).
  double GyroOutputSigma(double h) const;
};

struct EncoderNoise {
  double sigma = 0;              // [rad]
  double offset = 0;             // [rad]
  int ticks_per_revolution = 0;  // 0: no quantisation
};

struct SensorNoiseSettings {
  ForceTorqueNoise ft;
  ImuNoise imu;
  EncoderNoise encoders;           // joint encoders [rad at the joint]
  EncoderNoise motor_encoders;     // motor hall encoders [rad at the shaft] (iCub: 48 ticks per motor turn)
  double motor_current_sigma = 0;  // [A]
  uint64_t seed = 1;

  static SensorNoiseSettings Ideal() { return {}; }
  // The thesis-era iCub's sensors (2010-2011), every figure sourced in scenarios/README.md
  // ("The thesis' hardware"): strain-board F/T (16 bit, per-axis full scale and resolution,
  // start-up offsets, drift), the head's Xsens MTx at its bandwidth and 100 Hz output, with
  // bias; 4096-tick joint hall encoders; 48-tick motor halls. Scenario name "realistic" (also
  // "icub_2010").
  static SensorNoiseSettings Realistic();
  // Finer than the robot, white, no offsets (this project's earlier "realistic"): 16-bit F/T
  // with 0.3 N / 0.01 N m noise, a white-noise IMU at 1 kHz, 200 000-tick joint encoders.
  // Scenario name "fine".
  static SensorNoiseSettings Fine();
};

// Applies the settings to ideal readings; owns the random stream.
class NoiseModel {
 public:
  explicit NoiseModel(const SensorNoiseSettings& settings);
  void Reset();  // restart the random stream from the seed
  // Sizes the per-sensor state once, so that Corrupt() never allocates.
  void SetNumForceTorqueSensors(size_t n) {
    ft_force_.resize(n);
    ft_torque_.resize(n);
  }
  void Corrupt(sensors::SensorFrame& frame);
  const SensorNoiseSettings& settings() const { return settings_; }
  // For grading only: the offset F/T sensor `index` (RobotLayout::ft order) reads at `time`, the
  // constant one plus this run's start-up offset and drift (those only once the first frame
  // has drawn them).
  spatial::Wrench ForceTorqueOffset(size_t index, double time) const;

 private:
  Eigen::Vector3d Perturb(const Eigen::Vector3d& v, const VectorChannelNoise& noise);
  void CorruptEncoders(const EncoderNoise& encoder, Eigen::VectorXd& angles);
  void CorruptImu(sensors::ImuMeasurement& imu, double time);
  // The per-sensor start-up offsets and drift rates of this run (drawn at the first frame).
  struct RandomOffsets {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(), drift_rate = Eigen::Vector3d::Zero();
  };
  RandomOffsets Draw(const VectorChannelNoise& noise);
  static Eigen::Vector3d At(const RandomOffsets& r, double time) { return r.offset + time * r.drift_rate; }
  SensorNoiseSettings settings_;
  std::mt19937_64 generator_;         // sample noise
  std::mt19937_64 offset_generator_;  // start-up offsets and drift rates
  std::normal_distribution<double> normal_{0.0, 1.0};
  bool drawn_ = false;
  std::vector<RandomOffsets> ft_force_, ft_torque_;
  RandomOffsets gyro_bias_, accelerometer_bias_;
  // the IMU's filters and held output
  bool imu_started_ = false;
  double imu_last_time_ = 0, imu_next_output_ = 0;
  Eigen::Vector3d gyro_filtered_, accelerometer_filtered_, gyro_held_, accelerometer_held_;
};

// Rounds x to the nearest multiple of quantum (no-op for quantum <= 0).
double Quantize(double x, double quantum);

}  // namespace forcesim::sim
