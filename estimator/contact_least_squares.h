// Beyond the thesis: several skin contacts in one sub-graph, solved as pure forces at their
// points by least squares. The sub-graph's six Newton-Euler equations fix only the resultant
// wrench of its external forces; k point forces have 3k unknowns, so for k >= 2 the solution is
// never unique (two forces can squeeze along the line joining their points without changing the
// resultant). The rank says how much the equations determine.
#pragma once

#include "estimator/eog_data.h"

namespace forcesim::estimator {

// Moment rows of the system are divided by this length, so that force and moment rows are both
// in newtons and weigh alike in the least squares and its residual: a link's size.
constexpr double kMomentScale = 0.1;  // [m]

// resultant_at_point: the sub-graph's external resultant on `node` about `point_in_node` (node
// frame), as the post-order visit returned it. Needs ComputeNodePoses. Fills out.forces (one per contact, in each
// contact link's frame, minimum-norm solution), out.rank (from the singular values of the
// system itself), out.determined, out.residual_norm [N, moment rows / kMomentScale].
// Allocation-free (fixed 9 x 6 and 6 x 6 factorisations, any number of contacts).
void SolveContactForces(const EogModel& model, const EogMeasurements& measurements, int subgraph, int node,
                        const Eigen::Vector3d& point_in_node, const spatial::Wrench& resultant_at_point,
                        const EogData& data, SubgraphEstimate& out);

}  // namespace forcesim::estimator
