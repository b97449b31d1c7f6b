// How a table's columns become the channels of a MAT run log (scenarios/OUTPUTS.md, "run.mat"):
// a channel is a struct holding `data` (elements x samples), `timestamps` (1 x samples),
// `elements_names`, `units_of_measure` and `name`, as the iCub lab's loggers (robometry,
// YarpRobotLoggerDevice) lay out theirs, plus `frame` (the columns' {...} text).
#pragma once

#include <string>
#include <vector>

namespace forcesim::scenarios::recording {

struct MatChannel {
  std::vector<std::string> path;  // structs from the table's own down to the channel's
  std::vector<std::string> elements, units;
  std::string frame;
  int first_column = 0, count = 0;  // the table's columns [first, first + count)
  bool labels = false;              // a text column: data are 1-based indices into `labels`
};

// One column's header, "name [unit] {frame}" (unit and frame optional).
struct ColumnHeader {
  std::vector<std::string> parts;  // the name split at '.'
  std::string unit, frame;
};
ColumnHeader ParseColumnHeader(const std::string& column);

// The channels of a table whose column 0 is "time [s]": consecutive columns whose dotted names
// differ in one position only, with one unit and frame, are one channel named by the other parts
// and with that position's names as its elements (q.l_hip_pitch, q.l_hip_roll, ... -> channel q,
// elements l_hip_pitch, l_hip_roll, ...; motor.m0.current, motor.m1.current -> motor.current).
// A column without such a neighbour is a channel of one element, named by its whole name, and so
// is a label column (labels[i]: column i holds texts).
std::vector<MatChannel> PlanChannels(const std::vector<std::string>& columns, const std::vector<bool>& labels);

// sensors.csv's channels in YarpRobotLoggerDevice's names: joints_state.positions,
// FTs.<sensor> (f_x f_y f_z mu_x mu_y mu_z), gyros.<imu> (omega_x ...), accelerometers.<imu>
// (a_x ...), angular_accelerations.<imu> (this project's), motors_state.positions and
// motors_state.currents.
std::vector<MatChannel> PlanSensorChannels(const std::vector<std::string>& columns, const std::vector<bool>& labels);

// A MATLAB struct field name for `text`: letters, digits and '_', a letter first, at most 63.
std::string MatFieldName(const std::string& text);

}  // namespace forcesim::scenarios::recording
