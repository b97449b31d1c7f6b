// The estimator on a recorded sensor log: the runner's sensors.csv (and skin.csv) format, from
// the simulator or from any other source, the real robot included. See README "Sensor log format".
#pragma once

#include <string>

#include "estimator/whole_body_estimator.h"
#include "scenarios/robot_config.h"

namespace forcesim::scenarios {

struct OfflineOptions {
  std::string sensors_csv;  // required
  std::string skin_csv;     // optional; empty: skin.csv next to sensors_csv if present
  std::string robot_config;  // robot.yaml; empty: the project iCub (models/icub/robot.yaml)
  std::string urdf;         // the estimator's model; empty: the robot configuration's estimator_urdf
  bool fixed_base_kinematics = false;                     // else from the IMU
  Eigen::Vector3d gravity_in_base{0, 0, -9.81};            // fixed base only
  bool imu_has_angular_acceleration = false;              // else differentiated from the gyro
  int encoder_ticks_per_revolution = 200000;              // sets the differentiators' thresholds
  double gyro_sigma = 0.0055;                             // [rad/s]
  bool icub_window_search = true;                         // the differentiators' search: iCub's, else full
  std::string output_dir;   // receives estimates.csv and summary.txt
  bool plots = true;        // the run's PNG plots without the truth (plots/, gnuplot)
};

struct OfflineSummary {
  long rows = 0;
  double duration = 0;  // [s]
  std::string estimates_csv;
  std::vector<std::string> plots;  // PNG paths
  std::string table;
};

// Throws std::runtime_error with "<file>: line <n>: <column>: <expectation>" for a missing column,
// a non-number or non-finite value, non-increasing time, or a skin row naming an unknown link.
OfflineSummary RunOfflineEstimation(const OfflineOptions& options);
// The same with the robot configuration and the estimator's model already loaded (many logs of
// one robot; options.robot_config and options.urdf then only label the summary).
OfflineSummary RunOfflineEstimation(const OfflineOptions& options, const RobotConfig& robot,
                                    const estimator::EogModel& model);

}  // namespace forcesim::scenarios
