// MATLAB v7.3 logs in the offline sensor-log format: the iCub lab's YarpRobotLoggerDevice and
// robometry files (a root struct of channels, each with data, timestamps and elements_names) and
// this project's own run.mat, which lays out its sensors the same way. Without a mapping file the
// log is read as run.mat writes it: every FTs.<sensor> under its own name, the one gyros.<imu>,
// accelerometers.<imu> (and angular_accelerations.<imu>), joints_state.positions,
// motors_state.positions and .currents, the time as logged; skin.csv and description.sensors_yaml
// (what stands behind the log) are written beside the converted sensors.csv. A mapping file names a robot's own
// channels (named as in the robot's own logger configuration; none ships here):
//
//   root: robot_logger_device            # the file's root struct (YarpRobotLoggerDevice's name)
//   time: from_start                     # from_start (the first row at 0) or as_logged
//   joints: joints_state/positions       # [rad], named by its elements_names
//   ft:                                  # f_x f_y f_z [N], mu_x mu_y mu_z [N m], sensor frame
//     - {channel: FTs/l_arm_ft_sensor, sensor: l_arm_ft}
//   gyro: gyros/head_imu_0               # [rad/s], the URDF's IMU frame
//   accelerometer: accelerometers/head_imu_0   # [m/s^2]
//
// The rows are the joints' timestamps; every other channel is sampled and held at them, and rows
// start when every channel has data.
#pragma once

#include <string>

namespace forcesim::scenarios::offline {

struct MatLogConversion {
  std::string sensors_csv;   // the written log
  std::string sensors_yaml;  // the log's own description, written beside it (empty: none)
  std::string skin_csv;      // run.mat's skin stream, written beside it (empty: none)
  long rows = 0;
};

// True if `path` is an HDF5 file (a MAT v7.3 file is one).
bool IsMatV73File(const std::string& path);

// Reads mat_path (through mapping_file; empty: run.mat's own layout) and writes sensors.csv (and
// sensors.yaml, if the log holds one) into output_dir. Throws std::runtime_error naming the file,
// the channel and what was expected: a missing channel, a field of the wrong kind or size,
// non-finite values, timestamps that do not increase.
MatLogConversion ConvertMatLog(const std::string& mat_path, const std::string& mapping_file,
                               const std::string& output_dir);

}  // namespace forcesim::scenarios::offline
