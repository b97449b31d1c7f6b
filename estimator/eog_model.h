// The Enhanced Oriented Graph (thesis Sect. 3.3, Figs. 3.6 and 3.9), built once from a URDF and
// immutable afterwards.
//
//  - A node v is a rigid body: a URDF link together with the links fixed to it, except across an
//    F/T sensor. Its frame is the frame of its first link; its mass properties sum those links'.
//  - An edge e_{i,j} is a joint, oriented from the URDF parent node i to the child node j. In
//    kinematics its frame <e> is the child node frame (URDF joint frame = child link frame) and
//    is fixed in the child; the joint rotates the child about `axis_in_child`. In dynamics the
//    edge carries w_{i,j}, the wrench that i exerts on j (Sect. 3.3.1).
//  - An F/T sensor cuts its link into a backward sub-link (the parent node, which keeps the
//    joint) and a forward sub-link (the child node) with their own mass properties (Fig. 3.9);
//    its edge is a known wrench (black rhombus) in each of the two sub-graphs it separates.
//  - Cutting at the N sensors leaves N + 1 sub-graphs (Sect. 4.1); each solves for one unknown
//    wrench (white rhombus), placed at the contact the skin reports or, without one, at the
//    sub-graph's default point.
//
// Nothing here assumes iCub: names come from the URDF and the options.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "estimator/robot_description.h"

namespace forcesim::estimator {

struct EogNode {
  std::string name;                                             // name of its first URDF link
  double mass = 0;                                              // [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();                // C_v in the node frame [m]
  Eigen::Matrix3d inertia_about_com = Eigen::Matrix3d::Zero();  // I_v about C_v, node frame axes
  int parent_edge = -1;                                         // -1 for the root node
  std::vector<int> child_edges;
  int subgraph = -1;
};

struct EogEdge {
  std::string name;  // URDF joint name
  int parent_node = -1, child_node = -1;
  Eigen::Isometry3d X_parent_child_zero = Eigen::Isometry3d::Identity();  // at q = 0
  Eigen::Vector3d axis_in_child = Eigen::Vector3d::UnitZ();               // z_e, for joints
  // When z_e is +-x, +-y or +-z of the child frame: its index (0, 1, 2) and sign, so that the
  // joint rotation needs two columns of R0 (c col_b + s col_c) instead of a Rodrigues product.
  int axis_index = -1;
  double axis_sign = 1;
  int joint = -1;      // index into EogModel::joint_edges, -1 for an F/T cut
  int ft_sensor = -1;  // index into EogModel::ft_sensors, -1 for a joint
};

struct EogForceTorqueSensor {
  std::string name;
  int edge = -1;
  Eigen::Isometry3d X_child_sensor = Eigen::Isometry3d::Identity();  // sensor frame in the child node
  // child_to_parent: the reading is the wrench of the child (forward sub-link) on the parent
  // (backward sub-link), as iCub's sensors.
  spatial::FtMeasureDirection direction = spatial::FtMeasureDirection::kChildToParent;
  int parent_subgraph = -1, child_subgraph = -1;
  // Every sub-graph on the child side: child_subgraph and, through further sensors down the
  // chain, theirs (iCub 2's leg sensor: the leg and the foot). A contact on any of them breaks
  // the no-contact prediction of this sensor's reading (Sect. 4.3.2.1).
  std::vector<int> subgraphs_beyond;
};

// Where a URDF link lives in the graph.
struct EogLinkFrame {
  int node = -1;
  Eigen::Isometry3d X_node_link = Eigen::Isometry3d::Identity();
};

struct EogSubgraph {
  std::vector<int> nodes;       // in pre-order from the sub-graph's top node
  std::vector<int> ft_sensors;  // sensors on its boundary
  int default_node = -1;
  Eigen::Vector3d default_point_in_node = Eigen::Vector3d::Zero();
  std::string default_link;  // the link the default point was given on
  int default_link_index = -1;
  Eigen::Vector3d default_point_in_link = Eigen::Vector3d::Zero();
};

// A sub-graph re-arranged as a tree rooted at one of its nodes (Algorithm 4.2, line 5), built
// once per node so that moving the unknown costs nothing at run time.
struct EogRerootedTree {
  std::vector<int> order;        // breadth-first from the root: parents before children
  std::vector<int> parent_node;  // per entry of `order`, -1 for the root
  std::vector<int> parent_edge;  // per entry of `order`, -1 for the root
};

// A point where the unknown wrench of a sub-graph sits when the skin reports no contact there.
struct DefaultContact {
  std::string link;
  Eigen::Vector3d point_in_link = Eigen::Vector3d::Zero();
};

struct EogOptions {
  // Kinematic source (the black triangle of Sect. 3.3.2): the IMU frame (a URDF link), or a
  // fixed base with a known gravity.
  bool fixed_base = false;
  std::string imu_frame;                         // floating base: the IMU link
  std::string base_link;                         // fixed base: the grounded link
  Eigen::Vector3d gravity_in_base{0, 0, -9.81};  // fixed base: g in the base link frame
  // One per sub-graph at most; a sub-graph without an entry uses its top node's origin.
  std::vector<DefaultContact> default_contacts;
};

class EogModel {
 public:
  // Builds the graph. Throws DescriptionError naming the URDF and the option when the IMU frame or
  // base link is unknown, a default contact names an unknown link or two share a sub-graph, or a
  // sub-graph has no mass at all (its equations would say nothing).
  EogModel(const RobotDescription& robot, const EogOptions& options);

  const std::string& source_file() const { return source_file_; }
  const std::vector<EogNode>& nodes() const { return nodes_; }
  const std::vector<EogEdge>& edges() const { return edges_; }
  const std::vector<EogForceTorqueSensor>& ft_sensors() const { return ft_sensors_; }
  const std::vector<EogSubgraph>& subgraphs() const { return subgraphs_; }
  // The node's sub-graph rooted at the node.
  const EogRerootedTree& rerooted_tree(int node) const { return rerooted_trees_[node]; }
  // Movable joints: edge index per joint, in URDF order (the order of every joint vector).
  const std::vector<int>& joint_edges() const { return joint_edges_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const std::vector<std::string>& link_names() const { return link_names_; }
  const std::vector<EogLinkFrame>& link_frames() const { return link_frames_; }
  int num_joints() const { return static_cast<int>(joint_edges_.size()); }
  // Skin contacts one tick may report (two per link; the buffers are sized for it).
  int max_contacts() const { return 2 * static_cast<int>(link_names_.size()); }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int FindLink(const std::string& name) const;   // -1 when unknown
  int FindJoint(const std::string& name) const;  // -1 when unknown
  int FindForceTorqueSensor(const std::string& name) const;

  // Kinematic source: node and pose of the source frame in it (identity for a fixed base).
  bool fixed_base() const { return options_.fixed_base; }
  const std::string& imu_frame() const { return options_.imu_frame; }  // the IMU's link (may be empty on a fixed base)
  int source_node() const { return source_node_; }
  const Eigen::Isometry3d& X_node_source() const { return X_node_source_; }
  const Eigen::Vector3d& gravity_in_base() const { return options_.gravity_in_base; }
  // Pre-order visit from the source (Algorithm 4.1): node, the edge it is reached through and
  // whether that edge is traversed along its orientation (eq. 3.8) or against it (eq. 3.9).
  struct KinematicStep {
    int node = -1, edge = -1;
    bool along_edge = true;
  };
  const std::vector<KinematicStep>& kinematic_order() const { return kinematic_order_; }
  int root_node() const { return 0; }
  // Nodes on the child side of an F/T sensor (in the URDF tree), children before parents: what
  // the no-contact prediction of the sensors' readings needs (ft_prediction.h).
  const std::vector<int>& ft_distal_nodes() const { return ft_distal_nodes_; }

 private:
  // Construction, in order.
  void BuildNodesAndEdges(const RobotDescription& robot);
  void AddEdge(const RobotDescription& robot, int joint, int parent_node, int node,
               const Eigen::Isometry3d& X_parent_child);
  void BuildSubgraphs();
  void PlaceDefaultContacts();
  void BuildRerootedTrees();
  void BuildKinematicOrder();
  void FindFtDistalNodes();

  std::string source_file_;
  EogOptions options_;
  std::vector<EogNode> nodes_;
  std::vector<EogEdge> edges_;
  std::vector<EogForceTorqueSensor> ft_sensors_;
  std::vector<EogSubgraph> subgraphs_;
  std::vector<EogRerootedTree> rerooted_trees_;
  std::vector<int> joint_edges_;
  std::vector<std::string> joint_names_, link_names_;
  std::vector<EogLinkFrame> link_frames_;
  int source_node_ = -1;
  Eigen::Isometry3d X_node_source_ = Eigen::Isometry3d::Identity();
  std::vector<KinematicStep> kinematic_order_;
  std::vector<int> ft_distal_nodes_;
};

}  // namespace forcesim::estimator
