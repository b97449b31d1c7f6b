// iCub's own logs in the offline sensor-log format: yarpdatadumper (icub-main's dataDumper)
// writes one folder per port, each with a data.log of lines "<packet id> <time stamp> <values>"
// (the sender's time stamp, seconds). A mapping file says what each folder holds:
//
//   period: 0.01                          # rows on a uniform grid [s] (real stamps jitter), or
//   clock: left_arm_analog                # ... one stream's own stamps as the rows
//   joints:                               # /icub/<part>/state:o: joint positions [deg]
//     - {folder: left_arm_state, values: [l_shoulder_pitch, l_shoulder_roll, ..., "-", "-"]}
//     - {folder: left_leg_stateExt, format: stateExt, torques: true, values: [l_hip_pitch, ...]}
//   ft:                                   # /icub/<part>/analog:o: fx fy fz [N], tx ty tz [N m]
//     - {folder: left_arm_analog, sensor: l_arm_ft}
//   inertial: {folder: inertial, gyro_unit: deg/s}   # /icub/inertial, 12 values; optional
//   constants: {l_wrist_pitch: 0.0}       # joints not logged, held at an angle [rad]; optional
//
// Without an inertial stream the IMU columns are written as zeros and the log can only be
// estimated with kinematics from a link assumed fixed (CheckKinematicSource).
//
// format: stateExt reads /icub/<part>/stateExt:o's jointData bottles (yarp_joint_data.h): the
// joint positions [deg] and, with torques: true, the board's joint torques [N m] as columns
// tau_log.<joint> (offline --reference-prefix tau_log. grades against them); a line whose board
// flags them [fail] is left out and counted.
//
// "-" skips a value (e.g. the hand's joints on an arm's port). The inertial port carries Euler
// angles [deg], the accelerometer [m/s^2], the gyro (deg/s since icub-main of August 2011, rad/s
// before) and the magnetometer; the accelerometer and gyro are taken as read in the URDF's IMU
// frame. Every stream is sampled and held at the rows' times; rows start when every stream has
// data, with time counted from there.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace forcesim::scenarios::offline {

struct YarpLogConversion {
  std::string sensors_csv;  // the written log
  long rows = 0;
  std::string mapping_file;
  bool has_imu = true;                 // the mapping names an inertial stream
  std::vector<std::string> constants;  // joints held at a constant angle
  // Per data.log, the lines left out because their stamp repeats or goes back (the first sample at
  // each stamp is kept).
  std::vector<std::pair<std::string, long>> skipped_stamps;
  // Per stateExt:o data.log, the lines left out because the board flags the positions (or the
  // torques read) as [fail].
  std::vector<std::pair<std::string, long>> invalid_samples;
  double start_stamp = 0;  // the first row's time stamp [s, the sender's clock]: its time 0
};

// A log without an IMU needs kinematics from a link assumed fixed: throws robot::InputError
// "<mapping>: inertial: ..." naming the options that give one, unless `fixed_base` says so.
void CheckKinematicSource(const YarpLogConversion& log, bool fixed_base);

// The project iCub's mapping (models/icub/yarp_dumper.yaml).
std::string DefaultYarpMappingFile();

// Reads the folders under log_dir named by mapping_file and writes output_csv in the format of
// sensors.csv (scenarios/offline/README.md). Throws std::runtime_error naming the file, line and
// field: a missing folder or data.log, a line with too few values, a non-number or non-finite value,
// an unknown unit. Lines whose stamp repeats or goes back are left out and counted.
YarpLogConversion ConvertYarpDumperLog(const std::string& log_dir, const std::string& mapping_file,
                                       const std::string& output_csv);

}  // namespace forcesim::scenarios::offline