#include "estimator/wrench_pass.h"

#include <limits>
#include <stdexcept>
#include <string>

#include "estimator/contact_least_squares.h"
#include "estimator/kinematic_pass.h"
#include "estimator/tick_clones.h"

namespace forcesim::estimator {
namespace {

// With several contacts, the wrench through an edge that separates some of them from the first
// (the root of the re-rooted tree) depends on how the resultant is split: NaN there.
void MarkUndeterminedEdges(const EogModel& model, const EogMeasurements& m, const std::vector<int>& contacts,
                           int unknown_node, EogData& data) {
  const EogRerootedTree& tree = model.rerooted_tree(unknown_node);
  for (int v : tree.order) data.contacts_beyond_node[v] = 0;
  for (int c : contacts) ++data.contacts_beyond_node[model.link_frames()[m.contacts[c].link].node];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = static_cast<int>(tree.order.size()) - 1; i > 0; --i) {
    const int v = tree.order[i];
    data.contacts_beyond_node[tree.parent_node[i]] += data.contacts_beyond_node[v];
    if (data.contacts_beyond_node[v] > 0)
      data.edge_wrench_parent_on_child[tree.parent_edge[i]] = {Eigen::Vector3d::Constant(nan),
                                                               Eigen::Vector3d::Constant(nan)};
  }
}

}  // namespace

FORCESIM_TICK_CLONES spatial::Wrench SolveSubgraph(const EogModel& model, int unknown_node, EogData& data) {
  // The sub-graph re-arranged as a tree rooted at the unknown (Algorithm 4.2, line 5).
  const EogRerootedTree& tree = model.rerooted_tree(unknown_node);
  const int n = static_cast<int>(tree.order.size());

  // DynVisit in post-order: the wrench T_v that the neighbour toward the unknown exerts on v
  // balances v's momentum rate, the known wrenches on v and what v's other neighbours exert:
  // T_v = h_v - S_v + sum_k T_k (eqs. 3.13 / 3.14, the sign set by the edge direction).
  for (int v : tree.order) data.wrench_from_rerooted_parent[v] = data.inertial_wrench[v] - data.known_wrench_on_node[v];
  for (int i = n - 1; i > 0; --i) {  // children before parents; the root (i = 0) last
    const int v = tree.order[i], parent = tree.parent_node[i], edge = tree.parent_edge[i];
    const spatial::Wrench& T_v = data.wrench_from_rerooted_parent[v];
    spatial::Wrench& T_parent = data.wrench_from_rerooted_parent[parent];
    // The internal wrench of this edge is kept in the URDF orientation (parent on child, child frame).
    if (model.edges()[edge].child_node == v) {  // rerooted parent = the URDF parent: T_v is the edge's wrench
      data.edge_wrench_parent_on_child[edge] = T_v;
      T_parent = T_parent + spatial::TransportToParent(data.R_parent_child[edge], data.p_parent_child[edge], T_v);
    } else {  // reversed edge, rerooted parent = the URDF child: T_v seen from it is minus the edge's wrench
      const spatial::Wrench T_v_in_child =
          spatial::TransportToChild(data.R_parent_child[edge], data.p_parent_child[edge], T_v);
      T_parent = T_parent + T_v_in_child;
      data.edge_wrench_parent_on_child[edge] = spatial::Reaction(T_v_in_child);
    }
  }
  // At the root the balance leaves the unknown: the external wrench on the unknown's node.
  return data.wrench_from_rerooted_parent[unknown_node];
}

namespace {

// Momentum rate of every node about its origin, node frame (right-hand sides of eq. 3.11):
// f = m p_ddot_C (eq. 3.12), mu_C = I omega_dot + omega x I omega, moved to the origin.
FORCESIM_TICK_STEP void ComputeMomentumRates(const EogModel& model, EogData& data) {
  for (int v = 0; v < model.num_nodes(); ++v) {
    const EogNode& node = model.nodes()[v];
    const Eigen::Vector3d& w = data.omega[v];
    const Eigen::Vector3d& dw = data.omega_dot[v];
    const Eigen::Vector3d p_ddot_com = data.p_ddot[v] + dw.cross(node.com) + w.cross(w.cross(node.com));
    const Eigen::Vector3d f = node.mass * p_ddot_com;
    const Eigen::Vector3d mu_com = node.inertia_about_com * dw + w.cross(node.inertia_about_com * w);
    data.inertial_wrench[v] = {f, mu_com + node.com.cross(f)};
    data.known_wrench_on_node[v] = spatial::Wrench{};
  }
}

// Known wrenches (black rhombi): each F/T reading acts on both sub-links, oppositely.
FORCESIM_TICK_STEP void AddForceTorqueReadings(const EogModel& model, const EogMeasurements& m, EogData& data) {
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    const EogForceTorqueSensor& s = model.ft_sensors()[i];
    const EogEdge& edge = model.edges()[s.edge];
    const spatial::Wrench child_on_parent_in_sensor = spatial::ChildOnParentFromFtReading(m.ft[i], s.direction);
    const spatial::Wrench child_on_parent_in_child = spatial::TransportToParent(
        s.X_child_sensor.linear(), s.X_child_sensor.translation(), child_on_parent_in_sensor);
    const spatial::Wrench parent_on_child_in_child = spatial::Reaction(child_on_parent_in_child);
    data.known_wrench_on_node[edge.child_node] = data.known_wrench_on_node[edge.child_node] + parent_on_child_in_child;
    data.known_wrench_on_node[edge.parent_node] =
        data.known_wrench_on_node[edge.parent_node] +
        spatial::TransportToParent(data.R_parent_child[s.edge], data.p_parent_child[s.edge], child_on_parent_in_child);
    data.edge_wrench_parent_on_child[s.edge] = parent_on_child_in_child;
  }
}

// This tick's skin contacts grouped by sub-graph; throws std::invalid_argument for too many or
// an unknown link.
FORCESIM_TICK_STEP void GroupContactsBySubgraph(const EogModel& model, const EogMeasurements& m, EogData& data) {
  for (auto& c : data.contacts_of_subgraph) c.clear();
  if (static_cast<int>(m.contacts.size()) > model.max_contacts())
    throw std::invalid_argument("EOG measurements: " + std::to_string(m.contacts.size()) +
                                " skin contacts in one tick; expected at most " + std::to_string(model.max_contacts()));
  for (size_t i = 0; i < m.contacts.size(); ++i) {
    const int link = m.contacts[i].link;
    if (link < 0 || link >= static_cast<int>(model.link_frames().size()))
      throw std::invalid_argument("EOG measurements: contact " + std::to_string(i) + ": unknown link index " +
                                  std::to_string(link));
    const int g = model.nodes()[model.link_frames()[link].node].subgraph;
    data.contacts_of_subgraph[g].push_back(static_cast<int>(i));
  }
}

// Several contacts on sub-graph g: pure forces by least squares, then the internal wrenches again
// with every contact but the first known.
FORCESIM_TICK_STEP void SolveSeveralContacts(const EogModel& model, const EogMeasurements& m, int g, int node,
                                             const Eigen::Vector3d& point_in_node, const spatial::Wrench& at_point,
                                             bool& poses_ready, EogData& data, SubgraphEstimate& out) {
  const auto& contacts = data.contacts_of_subgraph[g];
  if (!poses_ready) ComputeNodePoses(model, data);
  poses_ready = true;
  SolveContactForces(model, m, g, node, point_in_node, at_point, data, out);
  for (size_t k = 1; k < contacts.size(); ++k) {
    const ContactForceEstimate& c = out.forces[k];
    const EogLinkFrame& f = model.link_frames()[c.link];
    const Eigen::Vector3d force_in_node = f.X_node_link.linear() * c.force_in_link;
    const Eigen::Vector3d point = f.X_node_link * c.point_in_link;
    data.known_wrench_on_node[f.node] =
        data.known_wrench_on_node[f.node] + spatial::Wrench{force_in_node, point.cross(force_in_node)};
  }
  SolveSubgraph(model, node, data);
  MarkUndeterminedEdges(model, m, contacts, node, data);
}

// Sub-graph g's unknown (Algorithm 4.2, lines 4-8): at its first skin contact, or at its default
// point where nothing touches it.
FORCESIM_TICK_STEP void EstimateSubgraph(const EogModel& model, const EogMeasurements& m, int g, bool& poses_ready,
                                         EogData& data) {
  const EogSubgraph& sub = model.subgraphs()[g];
  const auto& contacts = data.contacts_of_subgraph[g];
  SubgraphEstimate& out = data.subgraphs[g];
  out.contact = !contacts.empty();
  out.num_contacts = static_cast<int>(contacts.size());
  out.rank = 0;
  out.determined = false;
  out.residual_norm = 0;
  out.forces.clear();
  int node = sub.default_node;
  Eigen::Vector3d point_in_node = sub.default_point_in_node;
  if (out.contact) {
    const ContactLocation& first = m.contacts[contacts[0]];
    const EogLinkFrame& f = model.link_frames()[first.link];
    node = f.node;
    point_in_node = f.X_node_link * first.point_in_link;
    out.link = first.link;
    out.point_in_link = first.point_in_link;
  } else {
    out.link = sub.default_link_index;
    out.point_in_link = sub.default_point_in_link;
  }
  const spatial::Wrench at_origin = SolveSubgraph(model, node, data);
  const spatial::Wrench at_point = spatial::ShiftWrench(at_origin, Eigen::Vector3d::Zero(), point_in_node);
  const Eigen::Matrix3d R_node_link = model.link_frames()[out.link].X_node_link.linear();
  out.wrench_at_point_in_link = spatial::ExpressIn(R_node_link, at_point);
  if (contacts.size() >= 2) {
    SolveSeveralContacts(model, m, g, node, point_in_node, at_point, poses_ready, data, out);
  } else if (contacts.size() == 1) {
    out.rank = 6;
    out.determined = true;
  }
}

}  // namespace

FORCESIM_TICK_CLONES void ComputeWrenches(const EogModel& model, const EogMeasurements& m, EogData& data) {
  ComputeMomentumRates(model, data);
  AddForceTorqueReadings(model, m, data);
  GroupContactsBySubgraph(model, m, data);
  // One unknown per sub-graph (Algorithm 4.2, lines 4-8).
  bool poses_ready = false;
  for (size_t g = 0; g < model.subgraphs().size(); ++g)
    EstimateSubgraph(model, m, static_cast<int>(g), poses_ready, data);
  // Virtual joint torque sensors (eq. 4.1): the moment along the joint axis.
  for (int j = 0; j < model.num_joints(); ++j) {
    const int e = model.joint_edges()[j];
    data.joint_torques(j) = model.edges()[e].axis_in_child.dot(data.edge_wrench_parent_on_child[e].torque);
  }
}
}  // namespace forcesim::estimator
