// Algorithm 4.2: the dynamic EOG, one post-order visit per sub-graph, and the virtual joint
// torques of eq. 4.1.
#pragma once

#include "estimator/eog_data.h"

namespace forcesim::estimator {

// Needs ComputeKinematics first. For every node: its inertial wrench (eq. 3.11, 3.12) and the
// F/T readings acting on it; for every sub-graph: the unknown placed at its first skin contact (or
// its default point) as the root of a re-rooted tree, solved from the leaves (eqs. 3.13 when the
// unknown edge enters the node, 3.14 when it leaves it); then every internal wrench, every joint
// torque (eq. 4.1) and one SubgraphEstimate per sub-graph. With several contacts in a sub-graph
// the contacts are solved as pure forces by least squares (contact_least_squares.h) and the
// internal wrenches use them where they are determined (NaN on the edges between contacts).
// Allocation-free. Throws std::invalid_argument for a contact on an unknown link or more than
// EogModel::max_contacts() contacts.
void ComputeWrenches(const EogModel& model, const EogMeasurements& measurements, EogData& data);

// One post-order visit of the sub-graph of `unknown_node`, rooted there: fills
// data.wrench_from_rerooted_parent and data.edge_wrench_parent_on_child for the sub-graph's
// edges and returns the unknown wrench on that node (node frame, about its origin).
spatial::Wrench SolveSubgraph(const EogModel& model, int unknown_node, EogData& data);

}  // namespace forcesim::estimator
