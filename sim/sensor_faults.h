// Faults of the robot's own sensors (issue: the robot's failure modes), injected into what its
// software receives, the sensor frame after the noise, never into the truth. A fault acts on one
// channel from its start for its duration; every one is seeded and reproducible:
//
//   saturation  the value clipped to +-magnitude (a full scale)        [u]
//   dropout     no new value: the last one received is held, with its sample time (stale)
//   burst_loss  `lost` of every `of` frames not received (held, as dropout), from the start
//   nan         not a number (a board sending garbage the link layer passes)
//   garbage     uniform in +-magnitude instead of the value            [u]
//   offset      the value plus magnitude                               [u]
//   drift       plus magnitude x (t - start) (temperature)             [u/s]
//   bias_walk   plus a random walk of magnitude per sqrt(s) (a gyro's bias) [u/sqrt(s)]
//   spike       plus magnitude for one frame, at the start             [u]
//
// Channels: "ft.<sensor>" (its 6 axes), "ft.<sensor>.force" or ".torque" (3), one axis
// "ft.<sensor>.force.x"; "imu" (its 9 axes), "imu.angular_velocity", "imu.linear_acceleration",
// "imu.angular_acceleration" (3), one axis ".x/.y/.z"; "encoder.<joint>";
// "motor_encoder.<motor>". The unit u is the channel's: N, N m, rad/s, m/s^2, rad/s^2, rad.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sim/actuation_parameters.h"
#include "sim/sensor_frame.h"

namespace forcesim::sim {

struct SensorFault {
  enum class Kind { kSaturation, kDropout, kBurstLoss, kNan, kGarbage, kOffset, kDrift, kBiasWalk, kSpike };
  std::string channel;
  Kind kind = Kind::kOffset;
  double start = 0;                                           // [s]
  double duration = std::numeric_limits<double>::infinity();  // [s]
  double magnitude = 0;                                       // per kind, above
  int lost = 0, of = 0;                                       // burst_loss: frames
};

// The motors' names in the plant's order (MotorPlant::motor_names) for these parameters.
std::vector<std::string> MotorNames(const actuation::ActuationParameters& parameters,
                                    const std::vector<std::string>& joint_names);

// The kinds' names as scenarios write them ("saturation", ...), in Kind order.
const std::vector<std::string>& SensorFaultKindNames();

// The names a channel can refer to.
struct SensorChannelNames {
  std::vector<std::string> ft_sensors, joints, motors;  // RobotLayout / MotorPlant order
};

class SensorFaults {
 public:
  SensorFaults() = default;
  // Throws std::invalid_argument naming the channel and what was expected (an unknown sensor,
  // joint, motor, stream or axis; burst_loss without 0 < lost <= of).
  SensorFaults(std::vector<SensorFault> faults, const SensorChannelNames& names, uint64_t seed);
  void Reset();  // every fault's state and the random stream back to the start
  // The frame as the software receives it at frame.time, its sample times included (sized and
  // stamped: SizeSensorFrame, StampSensorFrame); dt [s] between frames (the bias walk's step).
  // Allocation-free.
  void Apply(sensors::SensorFrame& frame, double dt);
  const std::vector<SensorFault>& faults() const { return faults_; }
  // What fault f acts on, as its channel resolved: an F/T sensor (RobotLayout::ft order), the IMU,
  // a joint encoder (RobotLayout joint order) or a motor encoder (MotorNames order).
  struct Target {
    enum class Unit { kForceTorque, kImu, kJoint, kMotor } unit = Unit::kImu;
    int index = 0;
  };
  Target TargetOf(size_t f) const;
  // For grading only: the offset the offset and drift faults add to F/T sensor `sensor`
  // (RobotLayout::ft order) at `time`, per axis in its frame.
  spatial::Wrench ForceTorqueOffset(int sensor, double time) const;

 private:
  // One scalar of the frame: which stream, which sensor/joint/motor, which component.
  struct Slot {
    enum class Stream { kFtForce, kFtTorque, kGyro, kAccelerometer, kAngularAcceleration, kEncoder, kMotorEncoder };
    Stream stream;
    int index = 0, component = 0;
  };
  static double& Value(sensors::SensorFrame& frame, const Slot& slot);
  static double& SampleTime(sensors::SensorFrame& frame, const Slot& slot);  // its sensor's, joint's or motor's
  void ApplyOne(size_t f, sensors::SensorFrame& frame, double dt);

  std::vector<SensorFault> faults_;
  std::vector<std::vector<Slot>> slots_;              // per fault
  std::vector<std::vector<double>> held_;             // per fault and slot: the last value received
  std::vector<std::vector<double>> held_sampled_at_;  // and when it was sampled [s]
  std::vector<std::vector<double>> walk_;             // per fault and slot: the bias walk's value
  std::vector<long> frames_in_fault_;                 // per fault: frames since its start
  uint64_t seed_ = 1;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{-1.0, 1.0};
};

}  // namespace forcesim::sim
