// The front end of today's whole-body estimator, robotology/whole-body-estimators'
// wholeBodyDynamics device, as an alternative to the thesis' adaptive windows: first-order
// low-pass filters, each discretised by Tustin's rule without prewarping as its ctrlLibRT
// FirstOrderLowPassFilter is (libraries/ctrlLibRT/src/filters.cpp; icub-main's ctrlLib the same),
//   y[k] = (Ts (u[k] + u[k-1]) - (Ts - 2 tau) y[k-1]) / (2 tau + Ts),   tau = 1 / (2 pi fc),
// from a zero state. What it filters (WholeBodyDynamicsDevice.cpp, filterSensorsAndRemoveSensorOffsets):
//  - the F/T readings, after their offsets are removed;
//  - the IMU's gyro and proper acceleration (one cut-off); its angular acceleration is set to zero;
//  - the joint velocities (the boards' estimates on the robot; here the adaptive window's, as the
//    boards' own differentiator is not modelled) and, with use_joint_acceleration, the joint
//    accelerations, else zero (the iCub configurations' useJointAcceleration false);
//  - the joint positions are not filtered.
// Cut-offs: 3 Hz for all four in robots-configuration's iCubGenova02/04/07 wholebodydynamics.xml
// (2 Hz on the F/T in iCubGenova09/11); its period 0.01 s (defaultWholeBodyDynamicsPeriod).
// The group delay of each filter at low frequency is tau: 53 ms at 3 Hz, 80 ms at 2 Hz.
#pragma once

#include <Eigen/Core>

#include "estimator/eog_data.h"
#include "estimator/eog_model.h"

namespace forcesim::estimator {

class FirstOrderLowPass {
 public:
  // `size` channels, cut-off [Hz], sample time [s].
  FirstOrderLowPass(int size, double cutoff_hz, double sample_time);
  void Reset();  // zero state, as the device starts
  // Filters u in place, one sample of every channel. Allocation-free.
  void Filter(Eigen::Ref<Eigen::VectorXd> u);

 private:
  double b_ = 0, a_ = 0;  // y[k] = b (u[k] + u[k-1]) + a y[k-1]
  Eigen::VectorXd previous_input_, previous_output_;
};

struct LowPassFrontEndSettings {
  double ft_cutoff = 3, imu_cutoff = 3, joint_velocity_cutoff = 3, joint_acceleration_cutoff = 3;  // [Hz]
  bool use_joint_acceleration = false;
};

class LowPassFrontEnd {
 public:
  LowPassFrontEnd(const EogModel& model, const LowPassFrontEndSettings& settings, double sample_time);
  void Reset();
  // Filters `in` as above. An F/T sensor flagged by the input checks (its reading NaN) is left
  // out of its filter for that update and stays NaN. Allocation-free.
  void Apply(EogMeasurements& in, const InputFlags& flags);

 private:
  LowPassFrontEndSettings settings_;
  std::vector<FirstOrderLowPass> ft_;  // per sensor, 6 axes
  FirstOrderLowPass imu_, joint_velocity_, joint_acceleration_;
  Eigen::VectorXd wrench_ = Eigen::VectorXd::Zero(6), imu_sample_ = Eigen::VectorXd::Zero(6);
};

}  // namespace forcesim::estimator
