// sensors.yaml: what stands behind a sensor log's numbers, written by a run beside its
// sensors.csv: the sample time, the encoders' and the IMU's specifications, and the settings of
// the estimator that ran on those streams. Offline mode reads it from beside the log it is given
// (its options override it field by field), so that a simulated log is estimated as the run
// estimated it instead of with the real robot's defaults. A log without it (the real robot's)
// takes offline mode's defaults.
#pragma once

#include <optional>
#include <string>

#include "estimator/whole_body_estimator.h"

namespace forcesim::scenarios::recording {

struct SensorLogDescription {
  std::string source;         // the file it was read from
  double sample_time = 1e-3;  // [s] between rows of sensors.csv
  // Sensors (sim/noise_model.h): encoder quantisation and noise, whether the IMU measures its
  // angular acceleration, and the gyro's output noise.
  int encoder_ticks_per_revolution = 0;  // 0: no quantisation
  double encoder_sigma = 0;              // [rad]
  bool imu_angular_acceleration = false;
  double gyro_sigma = 0;  // [rad/s] at the simulator's step (the noise of each row's sample)
  // The run's estimator, when it had one.
  struct Estimator {
    bool fixed_base_kinematics = false;
    estimator::AdaptiveWindowSettings::Search window_search = estimator::AdaptiveWindowSettings::Search::kIcub;
    int velocity_window = 16, acceleration_window = 25, imu_window = 16;           // [samples]
    double velocity_threshold = 0, acceleration_threshold = 0, imu_threshold = 0;  // as the run set them
    double period = 1e-3;                                                          // [s] between its updates
    std::string joint_positions = "joint_encoders";  // joint_encoders, motor_encoders or mean
    int ft_offset_calibration_samples = 0;           // F/T offsets from the first samples (0: none)
    double ft_offset_calibration_start = 0;          // [s] from the log's first row
    bool exact_derivatives = false;                  // the simulator's dq, ddq instead of differentiated encoders
    // front_end: whole_body_dynamics, with its filters (estimator/low_pass_front_end.h); written only then
    std::optional<estimator::LowPassFrontEndSettings> low_pass;
  };
  std::optional<Estimator> estimator;
};

// `d` as YAML with a comment per field (what WriteSensorLogDescription writes).
std::string SensorLogDescriptionText(const SensorLogDescription& d);
// Writes `d` as YAML with a comment per field; throws std::runtime_error naming the file.
void WriteSensorLogDescription(const std::string& path, const SensorLogDescription& d);
// Throws InputError naming the file and the field.
SensorLogDescription LoadSensorLogDescription(const std::string& path);

}  // namespace forcesim::scenarios::recording