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

}  // namespace forcesim::estimator
