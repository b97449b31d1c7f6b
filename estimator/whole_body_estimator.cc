#include "estimator/whole_body_estimator.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "estimator/ft_prediction.h"
#include "estimator/kinematic_pass.h"
#include "estimator/wrench_pass.h"

namespace forcesim::estimator {

EstimatorSettings EstimatorSettings::ForSensors(int ticks_per_revolution, double encoder_sigma,
                                                bool imu_has_angular_acceleration, double gyro_sigma,
                                                double sample_time) {
  EstimatorSettings s;
  s.sample_time = sample_time;
  // Threshold D = quantum + 5 sigma: a window is then cut by the signal bending away from the fit,
  // not by noise outliers (with 3 sigma one sample in 370 would cut it); bounded below so an
  // ideal encoder still gets a window.
  const double quantum = ticks_per_revolution > 0 ? 2 * M_PI / ticks_per_revolution : 0;
  const double joint_threshold = std::max(1e-6, quantum + 5 * encoder_sigma);
  s.joint_velocity = {16, joint_threshold, sample_time, AdaptiveWindowSettings::Fits::kVelocityOnly};
  s.joint_acceleration = {25, joint_threshold, sample_time, AdaptiveWindowSettings::Fits::kAccelerationOnly};
  s.differentiate_imu_angular_velocity = !imu_has_angular_acceleration;
  s.imu_angular_acceleration = {16, std::max(1e-6, 5 * gyro_sigma), sample_time,
                                AdaptiveWindowSettings::Fits::kVelocityOnly};
  return s;
}

WholeBodyEstimator::WholeBodyEstimator(const EogModel& model, const EstimatorSettings& settings)
    : model_(model),
      settings_(settings),
      measurements_(model),
      data_(model),
      joint_velocity_(std::max(1, model.num_joints()), settings.joint_velocity),
      joint_acceleration_(std::max(1, model.num_joints()), settings.joint_acceleration),
      imu_differentiator_(3, settings.imu_angular_acceleration) {}

void WholeBodyEstimator::Reset() {
  joint_velocity_.Reset();
  joint_acceleration_.Reset();
  imu_differentiator_.Reset();
}

void WholeBodyEstimator::CheckFinite() const {
  const EogMeasurements& m = measurements_;
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("estimator input: " + what + " is not finite");
  };
  for (int j = 0; j < model_.num_joints(); ++j)
    if (!std::isfinite(m.q(j))) fail("encoder of joint '" + model_.joint_names()[j] + "'");
  if (!m.imu_angular_velocity.allFinite()) fail("IMU angular velocity");
  if (!m.imu_linear_acceleration.allFinite()) fail("IMU linear acceleration");
  if (!m.imu_angular_acceleration.allFinite()) fail("IMU angular acceleration");
  for (size_t i = 0; i < m.ft.size(); ++i)
    if (!m.ft[i].force.allFinite() || !m.ft[i].torque.allFinite())
      fail("F/T sensor '" + model_.ft_sensors()[i].name + "'");
  for (const ContactLocation& c : m.contacts)
    if (!c.point_in_link.allFinite()) fail("skin contact point");
}

void WholeBodyEstimator::Update() {
  CheckFinite();
  joint_velocity_.Update(measurements_.q);
  joint_acceleration_.Update(measurements_.q);
  measurements_.dq = joint_velocity_.velocity();
  measurements_.ddq = joint_acceleration_.acceleration();
  DifferentiateGyro();
  Estimate();
}

void WholeBodyEstimator::UpdateWithExactDerivatives() {
  CheckFinite();
  if (!measurements_.dq.allFinite() || !measurements_.ddq.allFinite())
    throw std::invalid_argument("estimator input: joint velocity or acceleration is not finite");
  DifferentiateGyro();  // the oracle replaces the encoders' derivatives, not the IMU's
  Estimate();
}

void WholeBodyEstimator::DifferentiateGyro() {
  if (!settings_.differentiate_imu_angular_velocity) return;
  imu_differentiator_.Update(measurements_.imu_angular_velocity);
  measurements_.imu_angular_acceleration = imu_differentiator_.velocity();
}

void WholeBodyEstimator::Estimate() {
  ComputeKinematics(model_, measurements_, data_);
  ComputeWrenches(model_, measurements_, data_);
  PredictForceTorque(model_, data_, PredictionNodes::kDistalToSensors);
}

}  // namespace forcesim::estimator
