#include "estimator/low_pass_front_end.h"

#include <cmath>

namespace forcesim::estimator {

FirstOrderLowPass::FirstOrderLowPass(int size, double cutoff_hz, double sample_time)
    : previous_input_(Eigen::VectorXd::Zero(size)), previous_output_(Eigen::VectorXd::Zero(size)) {
  const double tau = 1.0 / (2.0 * M_PI * cutoff_hz), ts = sample_time;
  b_ = ts / (2.0 * tau + ts);
  a_ = (2.0 * tau - ts) / (2.0 * tau + ts);
}

void FirstOrderLowPass::Reset() {
  previous_input_.setZero();
  previous_output_.setZero();
}

void FirstOrderLowPass::Filter(Eigen::Ref<Eigen::VectorXd> u) {
  const Eigen::VectorXd::Index n = u.size();
  for (Eigen::VectorXd::Index i = 0; i < n; ++i) {
    const double y = b_ * (u(i) + previous_input_(i)) + a_ * previous_output_(i);
    previous_input_(i) = u(i);
    previous_output_(i) = y;
    u(i) = y;
  }
}

LowPassFrontEnd::LowPassFrontEnd(const EogModel& model, const LowPassFrontEndSettings& settings, double sample_time)
    : settings_(settings),
      ft_(model.ft_sensors().size(), FirstOrderLowPass(6, settings.ft_cutoff, sample_time)),
      imu_(6, settings.imu_cutoff, sample_time),
      joint_velocity_(model.num_joints(), settings.joint_velocity_cutoff, sample_time),
      joint_acceleration_(model.num_joints(), settings.joint_acceleration_cutoff, sample_time) {}

void LowPassFrontEnd::Reset() {
  for (FirstOrderLowPass& f : ft_) f.Reset();
  imu_.Reset();
  joint_velocity_.Reset();
  joint_acceleration_.Reset();
}

void LowPassFrontEnd::Apply(EogMeasurements& in, const InputFlags& flags) {
  for (size_t i = 0; i < ft_.size(); ++i) {
    if (flags.ft[i] != InputFlag::kValid || flags.all_flagged) continue;  // NaN: kept out of the state
    wrench_ << in.ft[i].force, in.ft[i].torque;
    ft_[i].Filter(wrench_);
    in.ft[i].force = wrench_.head<3>();
    in.ft[i].torque = wrench_.tail<3>();
  }
  imu_sample_ << in.imu_angular_velocity, in.imu_linear_acceleration;
  imu_.Filter(imu_sample_);
  in.imu_angular_velocity = imu_sample_.head<3>();
  in.imu_linear_acceleration = imu_sample_.tail<3>();
  in.imu_angular_acceleration.setZero();
  joint_velocity_.Filter(in.dq);
  if (settings_.use_joint_acceleration)
    joint_acceleration_.Filter(in.ddq);
  else
    in.ddq.setZero();
}

}  // namespace forcesim::estimator
