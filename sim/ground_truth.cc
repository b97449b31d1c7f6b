#include "sim/ground_truth.h"

#include "sim/mujoco_eigen.h"

namespace forcesim::sim {

void SizeTruthFrame(const mjModel* m, const RobotLayout& layout, TruthFrame& truth) {
  const int n = layout.num_joints();
  truth.q = truth.dq = truth.ddq = truth.joint_torque = truth.external_joint_torque = Eigen::VectorXd::Zero(n);
  truth.contacts.clear();
  // one entry per robot side of a contact: two for a self-contact
  truth.contacts.reserve(2 * (m->nconmax > 0 ? m->nconmax : 1000));
  truth.external.assign(layout.num_links(), ExternalWrenchTruth{});
  truth.joint_wrench_parent_on_child_at_joint_in_child.assign(n, spatial::Wrench{});
  truth.ft.assign(layout.ft.size(), spatial::Wrench{});
  truth.link_position_world.assign(layout.num_links(), Eigen::Vector3d::Zero());
  truth.link_rotation_world.assign(layout.num_links(), Eigen::Matrix3d::Identity());
}

spatial::Wrench ComBasedToWrenchAt(const mjModel* m, const mjData* d, int b, const mjtNum* com_based,
                                   const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = Vec3(d->subtree_com + 3 * m->body_rootid[b]);
  return spatial::ShiftWrench({Vec3(com_based + 3), Vec3(com_based)}, c, p);
}

namespace {

// Link poses, joint and base state at t (mj_step1's kinematics; mj_step2 integrates without
// recomputing them; qacc is the forward-dynamics acceleration at t).
void ExtractState(const mjData* d, const RobotLayout& layout, const mjtNum* qpos_at_t, const mjtNum* qvel_at_t,
                  TruthFrame& truth) {
  for (int l = 0; l < layout.num_links(); ++l) {
    truth.link_position_world[l] = BodyPosition(d, layout.link_body[l]);
    truth.link_rotation_world[l] = BodyRotation(d, layout.link_body[l]);
  }
  for (int k = 0; k < layout.num_joints(); ++k) {
    truth.q(k) = qpos_at_t[layout.joint_qpos_adr[k]];
    truth.dq(k) = qvel_at_t[layout.joint_dof_adr[k]];
    truth.ddq(k) = d->qacc[layout.joint_dof_adr[k]];
  }
  // A free joint's qvel holds the linear velocity in the world frame and the angular velocity in
  // the body frame.
  const int root = layout.root_body;
  truth.base_position_world = BodyPosition(d, root);
  truth.base_orientation_world =
      Eigen::Quaterniond(d->xquat[4 * root], d->xquat[4 * root + 1], d->xquat[4 * root + 2], d->xquat[4 * root + 3]);
  if (layout.floating_base) {
    truth.base_linear_velocity_world = Vec3(qvel_at_t + layout.free_joint_dof_adr);
    truth.base_angular_velocity_world = BodyRotation(d, root) * Vec3(qvel_at_t + layout.free_joint_dof_adr + 3);
  }
}

// Exact IMU kinematics in the IMU frame (accelerations include gravity, as MuJoCo's cacc starts
// from -gravity at the world body).
void ExtractImu(const mjModel* m, const mjData* d, const RobotLayout& layout, TruthFrame& truth) {
  mjtNum velocity[6], acceleration[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, layout.imu.site, velocity, 1);
  mj_objectAcceleration(m, d, mjOBJ_SITE, layout.imu.site, acceleration, 1);
  truth.imu.angular_velocity = Vec3(velocity);
  truth.imu.angular_acceleration = Vec3(acceleration);
  truth.imu.linear_acceleration = Vec3(acceleration + 3);
  truth.imu.has_angular_acceleration = true;
}

// Contacts touching the robot, force on the robot link.
void ExtractContacts(const mjModel* m, const mjData* d, const RobotLayout& layout, TruthFrame& truth) {
  truth.contacts.clear();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.efc_address < 0) continue;
    const int link1 = layout.body_to_link[m->geom_bodyid[c.geom1]];
    const int link2 = layout.body_to_link[m->geom_bodyid[c.geom2]];
    if (link1 < 0 && link2 < 0) continue;
    mjtNum f_contact[6];
    mj_contactForce(m, d, i, f_contact);
    // contact frame rows: normal (from geom1 to geom2), tangents; the force is geom1's on geom2
    const Eigen::Vector3d force_on_2 = Mat3(c.frame).transpose() * Vec3(f_contact);
    const Eigen::Vector3d normal_1_to_2 = Vec3(c.frame);
    if (link2 >= 0) truth.contacts.push_back({link2, link1, Vec3(c.pos), normal_1_to_2, force_on_2});
    if (link1 >= 0) truth.contacts.push_back({link1, link2, Vec3(c.pos), -normal_1_to_2, -force_on_2});
  }
}

// External wrench per link from MuJoCo's cfrc_ext (contacts + xfrc_applied), about the centroid
// of the link's contact and push points.
void ExtractExternalWrenches(const mjModel* m, const mjData* d, const RobotLayout& layout,
                             const std::vector<ResolvedPush>& active_pushes, TruthFrame& truth) {
  for (ExternalWrenchTruth& e : truth.external) {
    e.active = false;
    e.num_points = 0;
    e.point_world.setZero();
  }
  auto add_point = [&](int link, const Eigen::Vector3d& p) {
    ExternalWrenchTruth& e = truth.external[link];
    e.point_world += (p - e.point_world) / (e.num_points + 1);
    ++e.num_points;
    e.active = true;
  };
  for (const ContactTruth& c : truth.contacts) add_point(c.link, c.position_world);
  for (const ResolvedPush& p : active_pushes) {
    const int b = layout.link_body[p.link];
    add_point(p.link, BodyPosition(d, b) + BodyRotation(d, b) * p.push.point_in_link);
  }
  for (int link = 0; link < layout.num_links(); ++link) {
    ExternalWrenchTruth& e = truth.external[link];
    const int b = layout.link_body[link];
    if (!e.active) e.point_world = BodyPosition(d, b);
    e.point_in_link = BodyRotation(d, b).transpose() * (e.point_world - BodyPosition(d, b));
    e.wrench_at_point_in_world = ComBasedToWrenchAt(m, d, b, d->cfrc_ext + 6 * b, e.point_world);
  }
}

// J^T w of every link's external wrench: each joint between the link and the root, its axis
// through its anchor, takes a . (torque about the point + (point - anchor) x force).
void ExtractExternalJointTorques(const mjModel* m, const mjData* d, const RobotLayout& layout, TruthFrame& truth) {
  truth.external_joint_torque.setZero();
  for (int link = 0; link < layout.num_links(); ++link) {
    const ExternalWrenchTruth& e = truth.external[link];
    if (!e.active) continue;
    for (int b = layout.link_body[link]; b > 0; b = m->body_parentid[b])
      for (int k = 0; k < layout.num_joints(); ++k) {
        if (layout.joint_body[k] != b) continue;
        const int j = layout.joint_id[k];
        const Eigen::Vector3d lever = e.point_world - Vec3(d->xanchor + 3 * j);
        truth.external_joint_torque(k) +=
            Vec3(d->xaxis + 3 * j)
                .dot(e.wrench_at_point_in_world.torque + lever.cross(e.wrench_at_point_in_world.force));
      }
  }
}

// Internal wrench at every joint (parent on child, about the joint origin, child frame) and the
// torque the joint transmits; at every F/T sensor the same internal wrench at its site, in the
// sensor convention.
void ExtractInternalWrenches(const mjModel* m, const mjData* d, const RobotLayout& layout, TruthFrame& truth) {
  for (int k = 0; k < layout.num_joints(); ++k) {
    const int b = layout.joint_body[k];
    const int j = layout.joint_id[k];
    const Eigen::Vector3d anchor = Vec3(d->xanchor + 3 * j);
    const spatial::Wrench w_world = ComBasedToWrenchAt(m, d, b, d->cfrc_int + 6 * b, anchor);
    truth.joint_wrench_parent_on_child_at_joint_in_child[k] = spatial::ExpressIn(BodyRotation(d, b), w_world);
    truth.joint_torque(k) = Vec3(d->xaxis + 3 * j).dot(w_world.torque);
  }
  for (size_t i = 0; i < layout.ft.size(); ++i) {
    const ForceTorqueSensorLayout& ft = layout.ft[i];
    const Eigen::Vector3d site = Vec3(d->site_xpos + 3 * ft.site);
    const spatial::Wrench parent_on_child_at_site_in_world =
        ComBasedToWrenchAt(m, d, ft.body, d->cfrc_int + 6 * ft.body, site);
    const spatial::Wrench parent_on_child_in_site =
        spatial::ExpressIn(Mat3(d->site_xmat + 9 * ft.site), parent_on_child_at_site_in_world);
    truth.ft[i] = spatial::FtReadingFromParentOnChild(parent_on_child_in_site, ft.direction);
  }
}

}  // namespace

void ExtractGroundTruth(const mjModel* m, const mjData* d, const RobotLayout& layout,
                        const std::vector<ResolvedPush>& active_pushes, const mjtNum* qpos_at_t,
                        const mjtNum* qvel_at_t, TruthFrame& truth) {
  ExtractState(d, layout, qpos_at_t, qvel_at_t, truth);
  ExtractImu(m, d, layout, truth);
  ExtractContacts(m, d, layout, truth);
  ExtractExternalWrenches(m, d, layout, active_pushes, truth);
  ExtractExternalJointTorques(m, d, layout, truth);
  ExtractInternalWrenches(m, d, layout, truth);
}

}  // namespace forcesim::sim
