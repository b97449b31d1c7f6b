// Wires the simulator's streams to the estimator by name: the SensorFrame (what the robot has)
// becomes the estimator's EogMeasurements; the TruthFrame is only used to grade. The robot's
// estimator options come from its configuration (models/robot_config/robot_config.h).
#pragma once

#include <string>
#include <vector>

#include "estimator/eog_data.h"
#include "estimator/eog_model.h"
#include "sim/robot_layout.h"
#include "sim/sensor_frame.h"
#include "sim/truth_frame.h"

namespace forcesim::scenarios::session {

// Index maps between a simulator layout and an estimator model; throws std::runtime_error naming
// any joint, F/T sensor or link that one side has and the other lacks.
struct SimEstimatorMap {
  SimEstimatorMap(const estimator::EogModel& model, const sim::RobotLayout& layout);
  std::vector<int> sim_joint_of_estimator_joint;
  std::vector<int> sim_ft_of_estimator_ft;
  std::vector<int> estimator_link_of_sim_link;
  std::vector<int> sim_link_of_estimator_link;  // -1 for links fused into sites in MuJoCo
  std::vector<int> subgraph_of_sim_link;        // the estimator's sub-graph each simulator link is in
};

// The external force on a sub-graph as the estimate has it, in the world frame with the given link
// orientations (the truth's, for grading and display only): its one contact's force, or its
// contacts' resultant. False, and f untouched, without a contact or when a contact link has no
// simulator body.
bool EstimatedExternalForceInWorld(const estimator::SubgraphEstimate& estimate, const SimEstimatorMap& map,
                                   const std::vector<Eigen::Matrix3d>& R_world_link, Eigen::Vector3d& f);

// Copies encoders, IMU, F/T readings, their sample times and skin contacts (not dq, ddq). When the IMU reports no
// angular acceleration, the estimator's is left as is (the estimator differentiates the gyro).
void CopySensorFrame(const sensors::SensorFrame& sensors, const SimEstimatorMap& map, estimator::EogMeasurements& out);

// The oracle path: exact joint velocities and accelerations from the truth.
void CopyExactDerivatives(const sim::TruthFrame& truth, const SimEstimatorMap& map, estimator::EogMeasurements& out);

}  // namespace forcesim::scenarios::session