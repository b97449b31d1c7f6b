#include "estimator/eog_data.h"

namespace forcesim::estimator {

EogMeasurements::EogMeasurements(const EogModel& model)
    : q(Eigen::VectorXd::Zero(model.num_joints())),
      dq(Eigen::VectorXd::Zero(model.num_joints())),
      ddq(Eigen::VectorXd::Zero(model.num_joints())),
      ft(model.ft_sensors().size()),
      ft_sampled_at(model.ft_sensors().size(), std::numeric_limits<double>::quiet_NaN()),
      q_sampled_at(Eigen::VectorXd::Constant(model.num_joints(), std::numeric_limits<double>::quiet_NaN())) {
  contacts.reserve(model.max_contacts());
}

EogData::EogData(const EogModel& model) {
  input_flags.ft.assign(model.ft_sensors().size(), InputFlag::kValid);
  input_flags.joints.assign(model.num_joints(), InputFlag::kValid);
  const size_t num_edges = model.edges().size();
  const size_t num_nodes = model.nodes().size();
  sin_q = Eigen::VectorXd::Zero(model.num_joints());
  cos_q = Eigen::VectorXd::Ones(model.num_joints());
  R_parent_child.assign(num_edges, Eigen::Matrix3d::Identity());
  p_parent_child.assign(num_edges, Eigen::Vector3d::Zero());
  omega.assign(num_nodes, Eigen::Vector3d::Zero());
  omega_dot.assign(num_nodes, Eigen::Vector3d::Zero());
  p_ddot.assign(num_nodes, Eigen::Vector3d::Zero());
  R_root_node.assign(num_nodes, Eigen::Matrix3d::Identity());
  p_root_node.assign(num_nodes, Eigen::Vector3d::Zero());
  inertial_wrench.assign(num_nodes, spatial::Wrench{});
  known_wrench_on_node.assign(num_nodes, spatial::Wrench{});
  wrench_from_rerooted_parent.assign(num_nodes, spatial::Wrench{});
  edge_wrench_parent_on_child.assign(num_edges, spatial::Wrench{});
  joint_torques = Eigen::VectorXd::Zero(model.num_joints());
  subgraphs.assign(model.subgraphs().size(), SubgraphEstimate{});
  for (auto& s : subgraphs) s.forces.reserve(model.max_contacts());
  contacts_beyond_node.assign(num_nodes, 0);
  predicted_ft.assign(model.ft_sensors().size(), spatial::Wrench{});
  predicted_wrench_parent_on_node.assign(num_nodes, spatial::Wrench{});
  contacts_of_subgraph.assign(model.subgraphs().size(), std::vector<int>{});
  for (auto& c : contacts_of_subgraph) c.reserve(model.max_contacts());
}

}  // namespace forcesim::estimator
