#include "estimator/whole_body_estimator.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "estimator/ft_prediction.h"
#include "estimator/kinematic_pass.h"
#include "estimator/wrench_pass.h"

namespace forcesim::estimator {
namespace {

// The kinematic source is flagged: no estimate of this tick is known (input_checks.h).
void MarkEverythingUnknown(EogData& data) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  auto unknown = [&](spatial::Wrench& w) { w.force.setConstant(kNaN), w.torque.setConstant(kNaN); };
  data.joint_torques.setConstant(kNaN);
  for (spatial::Wrench& w : data.edge_wrench_parent_on_child) unknown(w);
  for (spatial::Wrench& w : data.predicted_ft) unknown(w);
  for (SubgraphEstimate& g : data.subgraphs) {
    unknown(g.wrench_at_point_in_link);
    for (ContactForceEstimate& f : g.forces) f.force_in_link.setConstant(kNaN);
  }
}

}  // namespace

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
      input_checker_(model, settings.ft_full_scale, settings.max_sample_age),
      low_pass_(model, settings.low_pass, settings.sample_time),
      joint_velocity_(std::max(1, model.num_joints()), settings.joint_velocity),
      joint_acceleration_(std::max(1, model.num_joints()), settings.joint_acceleration),
      imu_differentiator_(3, settings.imu_angular_acceleration) {}

void WholeBodyEstimator::Reset() {
  input_checker_.Reset();
  low_pass_.Reset();
  inputs_checked_ = false;
  joint_velocity_.Reset();
  joint_acceleration_.Reset();
  imu_differentiator_.Reset();
}

// What the input checks do not cover: the skin's contact points (a simulator's, not a sensor's).
void WholeBodyEstimator::CheckFinite() const {
  for (const ContactLocation& c : measurements_.contacts)
    if (!c.point_in_link.allFinite()) throw std::invalid_argument("estimator input: skin contact point is not finite");
}

void WholeBodyEstimator::CheckInputs() {
  input_checker_.Check(measurements_, !model_.fixed_base(), data_.input_flags);
  inputs_checked_ = true;
}

void WholeBodyEstimator::Update() {
  if (!inputs_checked_) CheckInputs();
  inputs_checked_ = false;
  CheckFinite();
  joint_velocity_.Update(measurements_.q);
  joint_acceleration_.Update(measurements_.q);
  measurements_.dq = joint_velocity_.velocity();
  measurements_.ddq = joint_acceleration_.acceleration();
  DifferentiateGyro();
  if (settings_.front_end == EstimatorSettings::FrontEnd::kWholeBodyDynamics)
    low_pass_.Apply(measurements_, data_.input_flags);
  Estimate();
}

void WholeBodyEstimator::UpdateWithExactDerivatives() {
  if (!inputs_checked_) CheckInputs();
  inputs_checked_ = false;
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
  if (data_.input_flags.all_flagged) MarkEverythingUnknown(data_);
}

}  // namespace forcesim::estimator
