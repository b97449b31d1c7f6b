#include "scenarios/session/estimator_bridge.h"

#include <stdexcept>

namespace forcesim::scenarios::session {

SimEstimatorMap::SimEstimatorMap(const estimator::EogModel& model, const sim::RobotLayout& layout) {
  auto fail = [&](const std::string& what) {
    throw std::runtime_error("estimator model " + model.source_file() + " and scene " + layout.scene_file +
                             " disagree: " + what);
  };
  if (model.num_joints() != layout.num_joints()) fail("different numbers of joints");
  for (const auto& name : model.joint_names()) {
    const int k = layout.FindJoint(name);
    if (k < 0) fail("joint '" + name + "' is not in the scene");
    sim_joint_of_estimator_joint.push_back(k);
  }
  if (model.ft_sensors().size() != layout.ft.size()) fail("different numbers of F/T sensors");
  for (const auto& s : model.ft_sensors()) {
    const int k = layout.FindForceTorqueSensor(s.name);
    if (k < 0) fail("F/T sensor '" + s.name + "' is not in the scene");
    sim_ft_of_estimator_ft.push_back(k);
  }
  for (const auto& name : layout.link_names) {
    const int l = model.FindLink(name);
    if (l < 0) fail("link '" + name + "' is not in the URDF");
    estimator_link_of_sim_link.push_back(l);
  }
  sim_link_of_estimator_link.assign(model.link_names().size(), -1);
  for (size_t k = 0; k < estimator_link_of_sim_link.size(); ++k)
    sim_link_of_estimator_link[estimator_link_of_sim_link[k]] = static_cast<int>(k);
  for (const int l : estimator_link_of_sim_link)
    subgraph_of_sim_link.push_back(model.nodes()[model.link_frames()[l].node].subgraph);
}

bool EstimatedExternalForceInWorld(const estimator::SubgraphEstimate& e, const SimEstimatorMap& map,
                                   const std::vector<Eigen::Matrix3d>& R_world_link, Eigen::Vector3d& f) {
  if (!e.contact) return false;
  if (e.num_contacts == 1) {
    const int link = map.sim_link_of_estimator_link[e.link];
    if (link < 0) return false;
    f = R_world_link[link] * e.wrench_at_point_in_link.force;
    return true;
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const estimator::ContactForceEstimate& c : e.forces) {
    const int link = map.sim_link_of_estimator_link[c.link];
    if (link < 0) return false;
    sum += R_world_link[link] * c.force_in_link;
  }
  f = sum;
  return true;
}

void CopySensorFrame(const sensors::SensorFrame& s, const SimEstimatorMap& map, estimator::EogMeasurements& out) {
  for (size_t j = 0; j < map.sim_joint_of_estimator_joint.size(); ++j) {
    out.q(j) = s.joint_positions(map.sim_joint_of_estimator_joint[j]);
    out.q_sampled_at(j) = s.sampled_at.joints(map.sim_joint_of_estimator_joint[j]);
  }
  out.time = s.time;
  out.imu_sampled_at = s.sampled_at.imu;
  out.imu_angular_velocity = s.imu.angular_velocity;
  out.imu_linear_acceleration = s.imu.linear_acceleration;
  if (s.imu.has_angular_acceleration) out.imu_angular_acceleration = s.imu.angular_acceleration;
  for (size_t i = 0; i < map.sim_ft_of_estimator_ft.size(); ++i) {
    out.ft[i] = s.ft[map.sim_ft_of_estimator_ft[i]];
    out.ft_sampled_at[i] = s.sampled_at.ft[map.sim_ft_of_estimator_ft[i]];
  }
  out.contacts.clear();
  for (const sensors::SkinContact& c : s.skin)
    out.contacts.push_back({map.estimator_link_of_sim_link[c.link], c.centroid_in_link});
}

void CopyExactDerivatives(const sim::TruthFrame& t, const SimEstimatorMap& map, estimator::EogMeasurements& out) {
  for (size_t j = 0; j < map.sim_joint_of_estimator_joint.size(); ++j) {
    out.dq(j) = t.dq(map.sim_joint_of_estimator_joint[j]);
    out.ddq(j) = t.ddq(map.sim_joint_of_estimator_joint[j]);
  }
}

}  // namespace forcesim::scenarios::session