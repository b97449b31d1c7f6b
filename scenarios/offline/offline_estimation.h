// The estimator on a recorded sensor log: the runner's sensors.csv (and skin.csv) format, from
// the simulator or from any other source, the real robot included. See scenarios/offline/README.md.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "estimator/whole_body_estimator.h"
#include "models/robot_config/robot_config.h"

namespace forcesim::scenarios::offline {

struct OfflineOptions {
  std::string sensors_csv;   // required
  std::string skin_csv;      // optional; empty: skin.csv next to sensors_csv if present
  std::string robot_config;  // robot.yaml; empty: the project iCub (models/icub/robot.yaml)
  std::string urdf;          // the estimator's model; empty: the robot configuration's estimator_urdf
  // What stands behind the log (sensor_log_description.h): empty: sensors.yaml next to
  // sensors_csv if present; use_sensor_description = false: none.
  std::string sensor_description;
  bool use_sensor_description = true;
  // Each set one overrides the description; unset ones without a description take the default
  // in brackets (offline mode's defaults).
  std::optional<bool> fixed_base_kinematics;  // [false: from the IMU]
  // The link assumed fixed (a sole the robot stands on, a root on its pole), for fixed-base
  // kinematics; empty: the robot configuration's base_link. Setting it implies fixed_base_kinematics.
  std::string base_link;
  Eigen::Vector3d gravity_in_base{0, 0, -9.81};  // [m/s^2] in that link's frame; fixed base only
  // The standing foot changes: from each time [s from the first row, increasing] on, the link
  // assumed fixed is this one instead (gravity_in_base in its frame too). Implies fixed-base
  // kinematics; before the first, base_link's. Empty: one link throughout.
  std::vector<std::pair<double, std::string>> base_link_switches;
  std::optional<bool> imu_has_angular_acceleration;  // [false: differentiated from the gyro]
  std::optional<int> encoder_ticks_per_revolution;   // sets the differentiators' thresholds [200000]
  std::optional<double> gyro_sigma;                  // [rad/s] [0.0055]
  std::optional<estimator::AdaptiveWindowSettings::Search> window_search;  // [iCub's]
  // Columns "<reference_prefix><joint>" of the log (the robot's own joint-torque estimates, say)
  // that the estimated joint torques are graded against; empty: none.
  std::string reference_prefix;
  // F/T offsets known beforehand (a YAML file: <sensor>: {force: [x, y, z], torque: [x, y, z]},
  // N and N m in the sensor frame, measured minus true), subtracted from every reading: a
  // standing robot cannot calibrate at start-up as if nothing touched it. Empty: none.
  std::string ft_offsets;
  // F/T offsets from a window of the log, {T0, T1} [s from its first row], in which the robot
  // touches the world only at the links of window_contacts (none: nothing touches it): each
  // sensor calibrated against the prediction from its side without them (ft_offset_window.h). A
  // first pass over the window writes them to <output_dir>/ft_offsets.yaml; the whole log is then
  // estimated with them, in place of any start-up calibration. Excludes ft_offsets.
  std::optional<std::pair<double, double>> ft_offset_window;
  std::vector<std::string> window_contacts;  // URDF links
  // The log's absolute time at its time 0 (a yarpdatadumper log's first stamp) [s], for the
  // summary; unset: not known.
  std::optional<double> log_start_stamp;
  std::string output_dir;  // receives estimates.csv and summary.txt
  bool plots = true;       // the run's PNG plots without the truth (plots/, gnuplot)
  // Set from outside (main's SIGINT/SIGTERM handler): the estimation ends after the current row,
  // its files complete to that row and its summary saying why (nullptr: to the end of the log).
  const std::atomic<bool>* stop = nullptr;
};

struct OfflineSummary {
  long rows = 0;        // estimated (every row, or every k-th as the run's estimator period)
  double duration = 0;  // [s]
  std::string estimates_csv;
  std::vector<std::string> plots;  // PNG paths
  std::string table;
  std::string stopped;             // why the log was not read to its end (a signal); empty: it was
  std::string sensor_description;  // the sensors.yaml read, or empty
};

// Throws std::runtime_error with "<file>: line <n>: <column>: <expectation>" for a missing column,
// a non-number or non-finite value, non-increasing time, or a skin row naming an unknown link.
// The outputs of an earlier estimation in output_dir are removed first; a log that fails part-way
// (or a stop) leaves estimates*.csv complete to the last good row and a summary.txt whose
// STOPPED line says why, before the error is rethrown (a stop returns, with `stopped` set).
OfflineSummary RunOfflineEstimation(const OfflineOptions& options);
// The same with the robot configuration and the estimator's model already loaded (many logs of
// one robot; options.robot_config and options.urdf then only label the summary).
OfflineSummary RunOfflineEstimation(const OfflineOptions& options, const robot::RobotConfig& robot,
                                    const estimator::EogModel& model);

}  // namespace forcesim::scenarios::offline