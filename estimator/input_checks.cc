#include "estimator/input_checks.h"

#include <cmath>
#include <limits>

namespace forcesim::estimator {

const char* InputFlagName(InputFlag flag) {
  switch (flag) {
    case InputFlag::kNotFinite:
      return "not finite";
    case InputFlag::kSaturated:
      return "saturated";
    case InputFlag::kStale:
      return "stale";
    case InputFlag::kValid:
      break;
  }
  return "valid";
}

InputChecker::InputChecker(const EogModel& model, std::vector<spatial::Wrench> ft_full_scale, double max_sample_age)
    : ft_full_scale_(std::move(ft_full_scale)),
      max_sample_age_(max_sample_age),
      last_valid_q_(Eigen::VectorXd::Zero(model.num_joints())) {
  ft_full_scale_.resize(model.ft_sensors().size());  // missing sensors: not checked
}

void InputChecker::Reset() {
  last_valid_q_.setZero();
  last_gyro_.setZero();
  last_accelerometer_.setZero();
  last_angular_acceleration_.setZero();
}

// Sampled longer ago than the maximum age (a comparison with a NaN time is false: not checked).
bool InputChecker::Stale(double sampled_at, double now) const { return now - sampled_at > max_sample_age_ + 1e-9; }

InputFlag InputChecker::CheckForceTorque(size_t sensor, const spatial::Wrench& reading, double sampled_at,
                                         double now) const {
  if (!reading.force.allFinite() || !reading.torque.allFinite()) return InputFlag::kNotFinite;
  if (Stale(sampled_at, now)) return InputFlag::kStale;
  const spatial::Wrench& scale = ft_full_scale_[sensor];
  for (int k = 0; k < 3; ++k)
    if ((scale.force(k) > 0 && std::abs(reading.force(k)) >= scale.force(k)) ||
        (scale.torque(k) > 0 && std::abs(reading.torque(k)) >= scale.torque(k)))
      return InputFlag::kSaturated;
  return InputFlag::kValid;
}

void InputChecker::CheckJoints(EogMeasurements& in, InputFlags& flags) {
  for (int j = 0; j < in.q.size(); ++j) {
    flags.joints[j] = !std::isfinite(in.q(j))              ? InputFlag::kNotFinite
                      : Stale(in.q_sampled_at(j), in.time) ? InputFlag::kStale
                                                           : InputFlag::kValid;
    if (flags.joints[j] == InputFlag::kValid)
      last_valid_q_(j) = in.q(j);
    else
      in.q(j) = last_valid_q_(j);
  }
}

void InputChecker::CheckImu(EogMeasurements& in, InputFlags& flags) {
  const bool finite = in.imu_angular_velocity.allFinite() && in.imu_linear_acceleration.allFinite() &&
                      in.imu_angular_acceleration.allFinite();
  flags.imu = !finite                             ? InputFlag::kNotFinite
              : Stale(in.imu_sampled_at, in.time) ? InputFlag::kStale
                                                  : InputFlag::kValid;
  if (flags.imu == InputFlag::kValid) {
    last_gyro_ = in.imu_angular_velocity;
    last_accelerometer_ = in.imu_linear_acceleration;
    last_angular_acceleration_ = in.imu_angular_acceleration;
  } else {
    in.imu_angular_velocity = last_gyro_;
    in.imu_linear_acceleration = last_accelerometer_;
    in.imu_angular_acceleration = last_angular_acceleration_;
  }
}

void InputChecker::Check(EogMeasurements& in, bool imu_kinematics, InputFlags& flags) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  CheckJoints(in, flags);
  CheckImu(in, flags);
  flags.all_flagged = flags.imu != InputFlag::kValid && imu_kinematics;
  for (size_t i = 0; i < in.ft.size(); ++i) {
    flags.ft[i] = CheckForceTorque(i, in.ft[i], in.ft_sampled_at[i], in.time);
    if (flags.ft[i] != InputFlag::kValid || flags.all_flagged)
      in.ft[i].force.setConstant(kNaN), in.ft[i].torque.setConstant(kNaN);
  }
}

}  // namespace forcesim::estimator
