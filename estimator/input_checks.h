// The robot's software checks its inputs before each update, per channel: a value that is not a
// finite number, one sampled longer ago than the maximum age (stale: its frames are lost; checked
// where EogMeasurements carries the sample times), or an F/T axis at its sensor's full scale, is
// not used. What follows:
//  - an F/T sensor flagged: its reading is made NaN, so the two sub-graphs it bounds come out
//    NaN (their external wrenches and the joint torques computed through it; the controllers'
//    laws fall back on such joints, torque_fallback.h), while every other sub-graph is computed
//    from its own sensors as before: no sub-graph reads another's sensors;
//  - a joint encoder not finite or stale: its last valid angle is held, so the differentiators
//    stay finite (its velocity then decays to zero: the estimates go on, flagged);
//  - the IMU not finite or stale: its last valid reading is held; when it gives the kinematics (a
//    floating base) every estimate of the tick is NaN as well, the base's motion being unknown.
// The flags are in EogData::input_flags; nothing throws.
#pragma once

#include <vector>

#include "estimator/eog_data.h"
#include "estimator/eog_model.h"

namespace forcesim::estimator {

// "not finite", "saturated", "stale", or "valid".
const char* InputFlagName(InputFlag flag);

class InputChecker {
 public:
  // ft_full_scale: per F/T sensor (model order) and axis, its full scale [N, N m]; a reading at or
  // beyond it is saturated. Empty, or zero on an axis: that axis is not checked. max_sample_age
  // [s]: a value sampled longer ago is stale.
  InputChecker(const EogModel& model, std::vector<spatial::Wrench> ft_full_scale, double max_sample_age);
  void Reset();  // no valid reading seen yet
  // Checks and repairs `in` as above. imu_kinematics: the IMU gives the kinematics. Allocation-free.
  void Check(EogMeasurements& in, bool imu_kinematics, InputFlags& flags);

 private:
  InputFlag CheckForceTorque(size_t sensor, const spatial::Wrench& reading, double sampled_at, double now) const;
  bool Stale(double sampled_at, double now) const;
  void CheckJoints(EogMeasurements& in, InputFlags& flags);
  void CheckImu(EogMeasurements& in, InputFlags& flags);

  std::vector<spatial::Wrench> ft_full_scale_;
  double max_sample_age_;
  Eigen::VectorXd last_valid_q_;
  Eigen::Vector3d last_gyro_ = Eigen::Vector3d::Zero(), last_accelerometer_ = Eigen::Vector3d::Zero(),
                  last_angular_acceleration_ = Eigen::Vector3d::Zero();
};

}  // namespace forcesim::estimator
