#include "sim/external_ft_sensor.h"

#include "estimator/spatial.h"

namespace forcesim::sim {

ExternalForceTorqueSensor::ExternalForceTorqueSensor(const ExternalForceTorqueSensorSettings& settings,
                                                     const RobotLayout& layout)
    : settings_(settings), link_(layout.FindLink(settings.link)) {
  if (link_ < 0) throw SimError("external F/T sensor: link: unknown robot link '" + settings.link + "'");
  Reset();
}

void ExternalForceTorqueSensor::Reset() {
  generator_.seed(settings_.seed);
  normal_.reset();
}

spatial::Wrench ExternalForceTorqueSensor::TrueWrench(const TruthFrame& truth) const {
  const ExternalWrenchTruth& e = truth.external[link_];
  if (!e.active) return spatial::Wrench{};
  const Eigen::Matrix3d& R = truth.link_rotation_world[link_];
  const Eigen::Vector3d sensor_world = truth.link_position_world[link_] + R * settings_.point_in_link;
  const spatial::Wrench at_sensor = spatial::ShiftWrench(e.wrench_at_point_in_world, e.point_world, sensor_world);
  return spatial::ExpressIn(R, at_sensor);
}

bool ExternalForceTorqueSensor::Read(const TruthFrame& truth, spatial::Wrench& out) {
  out = TrueWrench(truth);
  for (int i = 0; i < 3; ++i) out.force(i) += settings_.force_sigma * normal_(generator_);
  for (int i = 0; i < 3; ++i) out.torque(i) += settings_.torque_sigma * normal_(generator_);
  return truth.external[link_].active;
}

}  // namespace forcesim::sim
