// Sect. 4.3.2.1: the F/T readings the model predicts when nothing touches the robot, the
// quantity compared with the measurements in Table 4.1 and thresholded for contact detection
// (eq. 6.1).
#pragma once

#include "estimator/eog_data.h"

namespace forcesim::estimator {

// Which nodes the backward pass visits: every node (data.predicted_wrench_parent_on_node then
// holds the whole tree's no-contact wrenches, the gravity compensator's eq. 6.5), or only the
// nodes distal to a sensor (EogModel::ft_distal_nodes), all that data.predicted_ft needs; the
// other nodes' entries are then left as they were.
enum class PredictionNodes { kWholeTree, kDistalToSensors };

// Needs ComputeKinematics and the inertial wrenches of ComputeWrenches. A classical RNEA
// backward pass with no external wrench gives, at each sensor, the wrench its distal side needs;
// data.predicted_ft holds it in the sensor's frame and convention (the same bits for either
// PredictionNodes: a distal node's children are distal). Allocation-free.
void PredictForceTorque(const EogModel& model, EogData& data, PredictionNodes nodes = PredictionNodes::kWholeTree);

// The other side's prediction: each sensor's reading when external wrenches act on its distal
// side alone (a foot on the floor, nothing else touching), which is what its proximal side needs.
// Newton-Euler on the proximal side (eq. 3.6 summed over its links): parent on child = the distal
// side's momentum rate minus the whole robot's, both at the sensor's child node. The F/T offsets
// of a robot standing on one foot are calibrated against it (ft_offset_calibration.h).
struct DistalContactPrediction {
  explicit DistalContactPrediction(const EogModel& model);
  std::vector<spatial::Wrench> predicted_ft;  // per sensor, in its frame and convention
  // Per node, node frame about its origin: its subtree's momentum rate (the backward pass) and the
  // whole robot's.
  std::vector<spatial::Wrench> subtree_wrench, whole_robot_wrench;
};
// Needs ComputeKinematics and the inertial wrenches of ComputeWrenches in data. Allocation-free.
void PredictForceTorqueWithDistalContacts(const EogModel& model, const EogData& data, DistalContactPrediction& out);

}  // namespace forcesim::estimator
