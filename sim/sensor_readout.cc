#include "sim/sensor_readout.h"

#include <algorithm>

#include "sim/mujoco_eigen.h"

namespace forcesim::sim {

void SizeSensorFrame(const RobotLayout& layout, sensors::SensorFrame& frame) {
  frame.ft.assign(layout.ft.size(), spatial::Wrench{});
  frame.joint_positions = Eigen::VectorXd::Zero(layout.num_joints());
  frame.skin.clear();
  frame.skin.reserve(layout.num_links());
  frame.sampled_at.ft.assign(layout.ft.size(), 0.0);
  frame.sampled_at.joints = Eigen::VectorXd::Zero(layout.num_joints());
}

void StampSensorFrame(double time, sensors::SensorFrame& frame) {
  frame.time = time;
  std::fill(frame.sampled_at.ft.begin(), frame.sampled_at.ft.end(), time);
  frame.sampled_at.imu = time;
  frame.sampled_at.joints.setConstant(time);
  frame.sampled_at.motors.setConstant(time);  // sized with the motors (Simulator)
}

void ReadIdealSensors(const mjData* d, const RobotLayout& layout, const mjtNum* qpos_at_t,
                      sensors::SensorFrame& frame) {
  // F/T: MuJoCo gives the wrench of the parent on the child's subtree in the site frame.
  for (size_t i = 0; i < layout.ft.size(); ++i) {
    const ForceTorqueSensorLayout& ft = layout.ft[i];
    const spatial::Wrench parent_on_child_in_site{Vec3(d->sensordata + ft.force_adr),
                                                  Vec3(d->sensordata + ft.torque_adr)};
    frame.ft[i] = spatial::FtReadingFromParentOnChild(parent_on_child_in_site, ft.direction);
  }

  // IMU: gyro and accelerometer are in the site frame; frameangacc is in the world frame.
  const ImuLayout& imu = layout.imu;
  frame.imu.angular_velocity = Vec3(d->sensordata + imu.gyro_adr);
  frame.imu.linear_acceleration = Vec3(d->sensordata + imu.accelerometer_adr);
  frame.imu.angular_acceleration =
      Mat3(d->site_xmat + 9 * imu.site).transpose() * Vec3(d->sensordata + imu.angular_acceleration_world_adr);
  frame.imu.has_angular_acceleration = true;

  for (int k = 0; k < layout.num_joints(); ++k) frame.joint_positions(k) = qpos_at_t[layout.joint_qpos_adr[k]];
}

void ReadTactileSkin(const mjModel* m, const mjData* d, const RobotLayout& layout,
                     const std::vector<ResolvedPush>& active_pushes, std::vector<sensors::SkinContact>& skin) {
  skin.clear();
  auto add_point = [&](int link, const Eigen::Vector3d& point_world) {
    const int b = layout.link_body[link];
    const Eigen::Vector3d p_in_link = BodyRotation(d, b).transpose() * (point_world - BodyPosition(d, b));
    for (sensors::SkinContact& s : skin) {
      if (s.link != link) continue;
      // running mean of the patch points
      s.centroid_in_link += (p_in_link - s.centroid_in_link) / (s.num_points + 1);
      ++s.num_points;
      return;
    }
    skin.push_back({link, p_in_link, 1});
  };
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.efc_address < 0) continue;  // excluded or inactive: no force, nothing to feel
    const int link1 = layout.body_to_link[m->geom_bodyid[c.geom1]];
    const int link2 = layout.body_to_link[m->geom_bodyid[c.geom2]];
    if (link1 >= 0) add_point(link1, Vec3(c.pos));
    if (link2 >= 0) add_point(link2, Vec3(c.pos));
  }
  for (const ResolvedPush& p : active_pushes) {
    if (!p.push.sensed_by_skin) continue;
    const int b = layout.link_body[p.link];
    add_point(p.link, BodyPosition(d, b) + BodyRotation(d, b) * p.push.point_in_link);
  }
}

}  // namespace forcesim::sim
