// The joint torques a wrench at a point of a link maps to through the kinematic chain, J^T w
// (thesis eq. 4.2: tau^E = J_E^T w^E): for every joint between the root and that link,
// tau_j = z_j . (mu + r_j x f) with r_j from the joint to the point; zero for the other joints.
// From the model and the joint angles of the last kinematic pass (EogData::R_parent_child,
// p_parent_child) only, as the robot would compute it from its encoders.
#pragma once

#include <Eigen/Core>

#include "estimator/eog_data.h"
#include "estimator/eog_model.h"
#include "estimator/spatial.h"

namespace forcesim::estimator {

// wrench_at_point_in_link: on `link`, about `point_in_link`, in the link frame. tau: one per
// model joint (resized once). Allocation-free when tau has the right size.
void JacobianTransposeWrench(const EogModel& model, const EogData& data, int link, const Eigen::Vector3d& point_in_link,
                             const spatial::Wrench& wrench_at_point_in_link, Eigen::VectorXd& tau);

}  // namespace forcesim::estimator
