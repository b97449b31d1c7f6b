#include "estimator/ft_prediction.h"

#include "estimator/tick_clones.h"

namespace forcesim::estimator {

namespace {

// Backward pass (eq. 3.6 on the tree) at node v: parent on node = own momentum rate + what the
// children need.
inline void VisitBackward(const EogModel& model, int v, EogData& data) {
  spatial::Wrench w = data.inertial_wrench[v];
  for (int e : model.nodes()[v].child_edges)
    w = w + spatial::TransportToParent(data.R_parent_child[e], data.p_parent_child[e],
                                       data.predicted_wrench_parent_on_node[model.edges()[e].child_node]);
  data.predicted_wrench_parent_on_node[v] = w;
}

}  // namespace

FORCESIM_TICK_CLONES void PredictForceTorque(const EogModel& model, EogData& data, PredictionNodes nodes) {
  // Children before parents: nodes are numbered so that children come after their parents.
  if (nodes == PredictionNodes::kWholeTree) {
    for (int v = model.num_nodes() - 1; v >= 0; --v) VisitBackward(model, v, data);
  } else {
    for (int v : model.ft_distal_nodes()) VisitBackward(model, v, data);
  }
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    const EogForceTorqueSensor& s = model.ft_sensors()[i];
    const spatial::Wrench parent_on_child = data.predicted_wrench_parent_on_node[model.edges()[s.edge].child_node];
    const spatial::Wrench parent_on_child_in_sensor =
        spatial::TransportToChild(s.X_child_sensor.linear(), s.X_child_sensor.translation(), parent_on_child);
    data.predicted_ft[i] = spatial::FtReadingFromParentOnChild(parent_on_child_in_sensor, s.direction);
  }
}

DistalContactPrediction::DistalContactPrediction(const EogModel& model)
    : predicted_ft(model.ft_sensors().size()),
      subtree_wrench(model.num_nodes()),
      whole_robot_wrench(model.num_nodes()) {}

void PredictForceTorqueWithDistalContacts(const EogModel& model, const EogData& data, DistalContactPrediction& out) {
  for (int v = model.num_nodes() - 1; v >= 0; --v) {  // children before parents
    spatial::Wrench w = data.inertial_wrench[v];
    for (int e : model.nodes()[v].child_edges)
      w = w + spatial::TransportToParent(data.R_parent_child[e], data.p_parent_child[e],
                                         out.subtree_wrench[model.edges()[e].child_node]);
    out.subtree_wrench[v] = w;
  }
  for (int v = 0; v < model.num_nodes(); ++v) {  // the root's subtree is the robot; parents first
    const int e = model.nodes()[v].parent_edge;
    out.whole_robot_wrench[v] = e < 0 ? out.subtree_wrench[v]
                                      : spatial::TransportToChild(data.R_parent_child[e], data.p_parent_child[e],
                                                                  out.whole_robot_wrench[model.edges()[e].parent_node]);
  }
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    const EogForceTorqueSensor& s = model.ft_sensors()[i];
    const int c = model.edges()[s.edge].child_node;
    spatial::Wrench parent_on_child = out.subtree_wrench[c];
    parent_on_child.force -= out.whole_robot_wrench[c].force;
    parent_on_child.torque -= out.whole_robot_wrench[c].torque;
    out.predicted_ft[i] = spatial::FtReadingFromParentOnChild(
        spatial::TransportToChild(s.X_child_sensor.linear(), s.X_child_sensor.translation(), parent_on_child),
        s.direction);
  }
}

}  // namespace forcesim::estimator
