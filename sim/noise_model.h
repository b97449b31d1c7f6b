// Seeded sensor imperfections per channel: Gaussian noise, constant offset, quantisation.
// All zero (the default) is the ideal sensor. The same seed gives the same streams.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "sim/sensor_frame.h"

namespace forcesim::sim {

struct VectorChannelNoise {
  double sigma = 0;                                   // standard deviation per axis
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();   // constant bias per axis
};

struct ForceTorqueNoise {
  VectorChannelNoise force;   // [N]
  VectorChannelNoise torque;  // [N m]
  // 16-bit converter (when bits > 0): readings are rounded to 2 * full_scale / 2^bits and
  // saturate at +-full_scale.
  int bits = 0;
  double force_full_scale = 0;   // [N]
  double torque_full_scale = 0;  // [N m]
};

struct ImuNoise {
  VectorChannelNoise angular_velocity;      // [rad/s]
  VectorChannelNoise linear_acceleration;   // [m/s^2]
  VectorChannelNoise angular_acceleration;  // [rad/s^2]
  bool provides_angular_acceleration = true;  // an Xsens MTx does not; then it reads 0
};

struct EncoderNoise {
  double sigma = 0;              // [rad]
  double offset = 0;             // [rad]
  int ticks_per_revolution = 0;  // 0: no quantisation
};

struct SensorNoiseSettings {
  ForceTorqueNoise ft;
  ImuNoise imu;
  EncoderNoise encoders;        // joint encoders [rad at the joint]
  EncoderNoise motor_encoders;  // motor hall encoders [rad at the shaft] (iCub: 48 ticks per motor turn)
  double motor_current_sigma = 0;  // [A]
  uint64_t seed = 1;

  static SensorNoiseSettings Ideal() { return {}; }
  // Settings of the order of iCub's sensors (used by the "realistic" scenarios).
  static SensorNoiseSettings Realistic();
  // The thesis-era robot's position sensors: "realistic" with the joints' absolute hall-effect
  // encoders at 4096 ticks per revolution (thesis Sect. 5.3, Table 5.1 gamma = 651.9 ticks/rad)
  // and the motors' hall sensors at 48 ticks per motor revolution. Its F/T and IMU are still
  // "realistic"'s (their sourcing is open work).
  static SensorNoiseSettings Icub2010();
};

// Applies the settings to ideal readings; owns the random stream.
class NoiseModel {
 public:
  explicit NoiseModel(const SensorNoiseSettings& settings);
  void Reset();  // restart the random stream from the seed
  void Corrupt(SensorFrame& frame);
  const SensorNoiseSettings& settings() const { return settings_; }

 private:
  Eigen::Vector3d Perturb(const Eigen::Vector3d& v, const VectorChannelNoise& noise);
  void CorruptEncoders(const EncoderNoise& encoder, Eigen::VectorXd& angles);
  SensorNoiseSettings settings_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// Rounds x to the nearest multiple of quantum (no-op for quantum <= 0).
double Quantize(double x, double quantum);

}  // namespace forcesim::sim
