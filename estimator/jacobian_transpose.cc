#include "estimator/jacobian_transpose.h"

namespace forcesim::estimator {

void JacobianTransposeWrench(const EogModel& model, const EogData& data, int link, const Eigen::Vector3d& point_in_link,
                             const spatial::Wrench& w, Eigen::VectorXd& tau) {
  if (tau.size() != model.num_joints()) tau.resize(model.num_joints());
  tau.setZero();
  const EogLinkFrame& frame = model.link_frames()[link];
  // the wrench in the link's node frame, about the node origin
  spatial::Wrench at = spatial::TransportToParent(frame.X_node_link.linear(), frame.X_node_link.translation(),
                                                  spatial::ShiftWrench(w, point_in_link, Eigen::Vector3d::Zero()));
  for (int node = frame.node; model.nodes()[node].parent_edge >= 0;) {
    const int e = model.nodes()[node].parent_edge;
    const EogEdge& edge = model.edges()[e];
    // the joint's axis passes through the child node's origin (joint frame = child frame)
    if (edge.joint >= 0) tau(edge.joint) = edge.axis_in_child.dot(at.torque);
    at = spatial::TransportToParent(data.R_parent_child[e], data.p_parent_child[e], at);
    node = edge.parent_node;
  }
}

}  // namespace forcesim::estimator
