// A control board's stateExt:o port as yarpdatadumper writes it: YARP's jointData
// (yarp/dev/stateExt.thrift) printed as a Bottle, its vectors in parentheses and, since the
// fields got validity flags, each vector followed by a vocab tag [ok] or [fail]:
//
//   (q0 q1 ...) [ok] (dq ...) [ok] (ddq ...) [ok] (motor q) [ok] (motor dq) [ok] (motor ddq) [ok]
//   (tau ...) [ok] (pwm ...) [ok] (current ...) [ok] (control modes) [ok] (interaction modes) [ok]
//
// Earlier YARP wrote the same vectors without the tags and with pidOutput in place of pwm and
// current (10 vectors), and before the motor fields 7: position, velocity, acceleration, torque,
// pidOutput, control and interaction modes. Positions are degrees, torques N m.
#pragma once

#include <string>
#include <vector>

namespace forcesim::scenarios::offline {

struct JointDataSample {
  std::vector<double> joint_position;  // [deg], board order
  std::vector<double> torque;          // [N m], the board's (the robot's own estimate)
  bool joint_position_valid = true;    // its tag is [ok], or the layout has no tags
  bool torque_valid = true;
  int vectors = 0;  // 11 (tagged), 10 or 7: which layout the line has
};

// Parses the values after the packet id and stamp. Throws std::runtime_error saying what was
// expected: an unbalanced parenthesis, a non-number or non-finite value, a tag other than [ok] or
// [fail], a vector count that is none of the layouts' (11 tagged, 10, 7).
JointDataSample ParseJointData(const std::string& bottle_text);

}  // namespace forcesim::scenarios::offline
