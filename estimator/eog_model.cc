#include "estimator/eog_model.h"

#include <algorithm>
#include <cmath>

namespace forcesim::estimator {
namespace {

[[noreturn]] void Fail(const std::string& file, const std::string& what) { throw DescriptionError(file + ": " + what); }

// Adds a link's mass properties (given in the link frame) to a node's, in the node frame
// (parallel-axis theorem about the new composite centre of mass).
void AddMass(EogNode& node, const LinkDescription& link, const Eigen::Isometry3d& X_node_link) {
  if (link.mass <= 0) return;
  const double m0 = node.mass, m1 = link.mass, m = m0 + m1;
  const Eigen::Vector3d c1 = X_node_link * link.com_in_link;
  const Eigen::Vector3d c = (m0 * node.com + m1 * c1) / m;
  auto shifted = [](const Eigen::Matrix3d& I, double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(I + mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d R = X_node_link.linear();
  node.inertia_about_com = shifted(node.inertia_about_com, m0, node.com - c) +
                           shifted(R * link.inertia_about_com_in_link * R.transpose(), m1, c1 - c);
  node.com = c;
  node.mass = m;
}

}  // namespace

EogModel::EogModel(const RobotDescription& robot, const EogOptions& options)
    : source_file_(robot.source_file), options_(options) {
  BuildNodesAndEdges(robot);
  BuildSubgraphs();
  PlaceDefaultContacts();
  BuildRerootedTrees();
  BuildKinematicOrder();
  FindFtDistalNodes();
}

// Nodes and edges: links fixed together form one node, except across an F/T sensor.
void EogModel::BuildNodesAndEdges(const RobotDescription& robot) {
  const int num_links = static_cast<int>(robot.links.size());
  link_frames_.assign(num_links, EogLinkFrame{});
  for (const auto& link : robot.links) link_names_.push_back(link.name);
  nodes_.push_back(EogNode{});
  nodes_[0].name = robot.links[robot.root_link].name;
  link_frames_[robot.root_link] = {0, Eigen::Isometry3d::Identity()};
  AddMass(nodes_[0], robot.links[robot.root_link], Eigen::Isometry3d::Identity());
  for (size_t j = 0; j < robot.joints.size(); ++j) {  // parents precede children
    const JointDescription& joint = robot.joints[j];
    const EogLinkFrame parent = link_frames_[joint.parent_link];
    const int ft = robot.ForceTorqueSensorOnJoint(static_cast<int>(j));
    const Eigen::Isometry3d X_parent_child = parent.X_node_link * joint.X_parent_child;
    if (!joint.movable() && ft < 0) {
      link_frames_[joint.child_link] = {parent.node, X_parent_child};
      AddMass(nodes_[parent.node], robot.links[joint.child_link], X_parent_child);
      continue;
    }
    const int node = static_cast<int>(nodes_.size());
    nodes_.push_back(EogNode{});
    nodes_[node].name = robot.links[joint.child_link].name;
    link_frames_[joint.child_link] = {node, Eigen::Isometry3d::Identity()};
    AddMass(nodes_[node], robot.links[joint.child_link], Eigen::Isometry3d::Identity());

    AddEdge(robot, static_cast<int>(j), parent.node, node, X_parent_child);
  }
  // F/T sensors keep the URDF's sensor order.
  std::vector<EogForceTorqueSensor> ordered;
  for (const auto& d : robot.ft_sensors)
    for (const auto& s : ft_sensors_)
      if (s.name == d.name) ordered.push_back(s);
  ft_sensors_ = ordered;
  for (size_t i = 0; i < ft_sensors_.size(); ++i) edges_[ft_sensors_[i].edge].ft_sensor = static_cast<int>(i);
}

// The edge of joint j (movable, or fixed with an F/T sensor) from the parent node to the child's.
void EogModel::AddEdge(const RobotDescription& robot, int j, int parent_node, int node,
                       const Eigen::Isometry3d& X_parent_child) {
  const JointDescription& joint = robot.joints[j];
  const int ft = robot.ForceTorqueSensorOnJoint(j);
  EogEdge edge;
  edge.name = joint.name;
  edge.parent_node = parent_node;
  edge.child_node = node;
  edge.X_parent_child_zero = X_parent_child;
  edge.axis_in_child = joint.axis_in_child;
  for (int a = 0; a < 3; ++a)
    if (std::abs(std::abs(joint.axis_in_child(a)) - 1) < 1e-15) {
      edge.axis_index = a;
      edge.axis_sign = joint.axis_in_child(a) > 0 ? 1 : -1;
    }
  const int e = static_cast<int>(edges_.size());
  if (joint.movable()) {
    edge.joint = static_cast<int>(joint_edges_.size());
    joint_edges_.push_back(e);
    joint_names_.push_back(joint.name);
  } else {
    const ForceTorqueSensorDescription& d = robot.ft_sensors[ft];
    edge.ft_sensor = static_cast<int>(ft_sensors_.size());
    EogForceTorqueSensor s;
    s.name = d.name;
    s.edge = e;
    s.X_child_sensor = d.X_child_sensor;
    s.direction = d.direction;
    ft_sensors_.push_back(s);
  }
  edges_.push_back(edge);
  nodes_[node].parent_edge = e;
  nodes_[parent_node].child_edges.push_back(e);
}

// Sub-graphs: cut at every F/T edge (Sect. 4.1, step 1 of the dynamic EOG).
void EogModel::BuildSubgraphs() {
  for (int top = 0; top < num_nodes(); ++top) {
    if (nodes_[top].subgraph >= 0) continue;
    const int g = static_cast<int>(subgraphs_.size());
    subgraphs_.push_back(EogSubgraph{});
    std::vector<int> stack{top};
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      nodes_[v].subgraph = g;
      subgraphs_[g].nodes.push_back(v);
      for (auto it = nodes_[v].child_edges.rbegin(); it != nodes_[v].child_edges.rend(); ++it)
        if (edges_[*it].ft_sensor < 0) stack.push_back(edges_[*it].child_node);
    }
    subgraphs_[g].default_node = top;
    subgraphs_[g].default_link = nodes_[top].name;
  }
  for (auto& s : ft_sensors_) {
    s.parent_subgraph = nodes_[edges_[s.edge].parent_node].subgraph;
    s.child_subgraph = nodes_[edges_[s.edge].child_node].subgraph;
    subgraphs_[s.parent_subgraph].ft_sensors.push_back(static_cast<int>(&s - ft_sensors_.data()));
    subgraphs_[s.child_subgraph].ft_sensors.push_back(static_cast<int>(&s - ft_sensors_.data()));
  }
  for (auto& s : ft_sensors_) {
    s.subgraphs_beyond = {s.child_subgraph};
    for (size_t k = 0; k < s.subgraphs_beyond.size(); ++k)
      for (const auto& further : ft_sensors_)
        if (further.parent_subgraph == s.subgraphs_beyond[k]) s.subgraphs_beyond.push_back(further.child_subgraph);
  }
  for (size_t g = 0; g < subgraphs_.size(); ++g) {
    double mass = 0;
    for (int v : subgraphs_[g].nodes) mass += nodes_[v].mass;
    if (mass <= 0)
      Fail(source_file_, "sub-graph of link '" + nodes_[subgraphs_[g].nodes[0]].name +
                             "' has no mass; its Newton-Euler equations carry no information");
  }
}

// Default unknowns (Algorithm 4.2, line 4: a fictitious rhombus where nothing is touched).
void EogModel::PlaceDefaultContacts() {
  std::vector<bool> has_default(subgraphs_.size(), false);
  for (const DefaultContact& d : options_.default_contacts) {
    const int link = FindLink(d.link);
    if (link < 0) Fail(source_file_, "default contact: unknown link '" + d.link + "'");
    const EogLinkFrame& f = link_frames_[link];
    const int g = nodes_[f.node].subgraph;
    if (has_default[g])
      Fail(source_file_, "default contact on '" + d.link + "': sub-graph of '" + subgraphs_[g].default_link +
                             "' already has one; expected at most one per sub-graph");
    has_default[g] = true;
    subgraphs_[g].default_node = f.node;
    subgraphs_[g].default_point_in_node = f.X_node_link * d.point_in_link;
    subgraphs_[g].default_link = d.link;
  }
  for (auto& sub : subgraphs_) {
    sub.default_link_index = FindLink(sub.default_link);
    sub.default_point_in_link = link_frames_[sub.default_link_index].X_node_link.inverse() * sub.default_point_in_node;
  }
}

// Every sub-graph re-rooted at each of its nodes (F/T edges are the cuts).
void EogModel::BuildRerootedTrees() {
  rerooted_trees_.assign(nodes_.size(), EogRerootedTree{});
  for (int root = 0; root < num_nodes(); ++root) {
    EogRerootedTree& tree = rerooted_trees_[root];
    tree.order = {root};
    tree.parent_node = {-1};
    tree.parent_edge = {-1};
    for (size_t i = 0; i < tree.order.size(); ++i) {
      const int v = tree.order[i];
      auto visit = [&](int edge, int neighbour) {
        if (edges_[edge].ft_sensor >= 0 || neighbour == tree.parent_node[i]) return;
        tree.order.push_back(neighbour);
        tree.parent_node.push_back(v);
        tree.parent_edge.push_back(edge);
      };
      if (nodes_[v].parent_edge >= 0) visit(nodes_[v].parent_edge, edges_[nodes_[v].parent_edge].parent_node);
      for (int e : nodes_[v].child_edges) visit(e, edges_[e].child_node);
    }
  }
}

// Kinematic source (Sect. 3.3.2) and the pre-order visit from it (Algorithm 4.1).
void EogModel::BuildKinematicOrder() {
  const std::string& source_link = options_.fixed_base ? options_.base_link : options_.imu_frame;
  const int link = FindLink(source_link);
  if (link < 0)
    Fail(source_file_,
         std::string(options_.fixed_base ? "base link" : "IMU frame") + ": unknown link '" + source_link + "'");
  source_node_ = link_frames_[link].node;
  X_node_source_ = link_frames_[link].X_node_link;
  if (options_.fixed_base) options_.gravity_in_base = X_node_source_.linear() * options_.gravity_in_base;
  std::vector<bool> visited(nodes_.size(), false);
  std::vector<KinematicStep> stack{{source_node_, -1, true}};
  while (!stack.empty()) {
    const KinematicStep step = stack.back();
    stack.pop_back();
    visited[step.node] = true;
    kinematic_order_.push_back(step);
    const EogNode& n = nodes_[step.node];
    for (auto it = n.child_edges.rbegin(); it != n.child_edges.rend(); ++it)
      if (!visited[edges_[*it].child_node]) stack.push_back({edges_[*it].child_node, *it, true});
    if (n.parent_edge >= 0 && !visited[edges_[n.parent_edge].parent_node])
      stack.push_back({edges_[n.parent_edge].parent_node, n.parent_edge, false});
  }
}

// Nodes on the child side of an F/T cut, children first (nodes are numbered parents first).
void EogModel::FindFtDistalNodes() {
  std::vector<bool> distal(nodes_.size(), false);
  for (int v = 0; v < num_nodes(); ++v) {
    const int e = nodes_[v].parent_edge;
    distal[v] = e >= 0 && (edges_[e].ft_sensor >= 0 || distal[edges_[e].parent_node]);
  }
  for (int v = num_nodes() - 1; v >= 0; --v)
    if (distal[v]) ft_distal_nodes_.push_back(v);
}

int EogModel::FindLink(const std::string& name) const {
  const auto it = std::find(link_names_.begin(), link_names_.end(), name);
  return it == link_names_.end() ? -1 : static_cast<int>(it - link_names_.begin());
}

int EogModel::FindJoint(const std::string& name) const {
  const auto it = std::find(joint_names_.begin(), joint_names_.end(), name);
  return it == joint_names_.end() ? -1 : static_cast<int>(it - joint_names_.begin());
}

int EogModel::FindForceTorqueSensor(const std::string& name) const {
  for (size_t i = 0; i < ft_sensors_.size(); ++i)
    if (ft_sensors_[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace forcesim::estimator
