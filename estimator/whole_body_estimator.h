// The estimator as the robot runs it each tick: encoders, IMU, F/T and skin in; joint
// velocities and accelerations by adaptive-window least squares (Janabi-Sharifi et al. 2000,
// as the thesis and iDyn); then Algorithm 4.1, Algorithm 4.2 with eq. 4.1, and the no-contact
// F/T prediction of Sect. 4.3.2.1.
//
// Two input paths, kept apart:
//  - Update(): the caller fills input() with q, the IMU, the F/T readings and the skin contacts;
//    dq and ddq (and the IMU's angular acceleration when the IMU has none) are differentiated here.
//  - UpdateWithExactDerivatives(): the caller also supplies dq and ddq (an "oracle", e.g. the
//    simulator's truth), for exactness tests; only the gyro is differentiated, when the IMU has no
//    angular acceleration output. The low-pass front end, if chosen, runs on the first path only.
#pragma once

#include "estimator/adaptive_window_differentiator.h"
#include "estimator/eog_data.h"
#include "estimator/eog_model.h"
#include "estimator/input_checks.h"
#include "estimator/low_pass_front_end.h"

namespace forcesim::estimator {

struct EstimatorSettings {
  double sample_time = 1e-3;  // [s]
  // Joint velocity: linear fit; joint acceleration: quadratic fit (iCub's wholeBodyDynamics uses
  // windows of 16 and 25 samples). Thresholds: encoder quantum plus 5 sigma of the encoder noise.
  AdaptiveWindowSettings joint_velocity{16, 2e-3, 1e-3, AdaptiveWindowSettings::Fits::kVelocityOnly};
  AdaptiveWindowSettings joint_acceleration{25, 2e-3, 1e-3, AdaptiveWindowSettings::Fits::kAccelerationOnly};
  // The IMU's angular acceleration from its gyro (linear fit), when the IMU does not provide it.
  bool differentiate_imu_angular_velocity = false;
  AdaptiveWindowSettings imu_angular_acceleration{16, 0.02, 1e-3, AdaptiveWindowSettings::Fits::kVelocityOnly};
  // The window search of all three differentiators (adaptive_window_differentiator.h).
  void SetWindowSearch(AdaptiveWindowSettings::Search search) {
    joint_velocity.search = joint_acceleration.search = imu_angular_acceleration.search = search;
  }
  // Per F/T sensor (model order) and axis, its full scale [N, N m], for the input checks
  // (input_checks.h); empty: no saturation check.
  std::vector<spatial::Wrench> ft_full_scale;
  // A channel whose value was sampled longer ago than this [s] is stale (input_checks.h); the
  // default is the timeout of YARP's multipleanalogsensorsclient (its `timeout`, 0.01 s), which
  // sets MAS_TIMEOUT on the robot's F/T and IMU streams. Infinity: not checked.
  double max_sample_age = 0.01;
  // What feeds the passes: the thesis' adaptive windows (the velocities and accelerations
  // differentiated, the rest as read), or today's wholeBodyDynamics front end on top of them
  // (low_pass_front_end.h: F/T, IMU and joint velocities low-pass filtered, accelerations zero).
  enum class FrontEnd { kAdaptiveWindows, kWholeBodyDynamics } front_end = FrontEnd::kAdaptiveWindows;
  LowPassFrontEndSettings low_pass;
  // Settings for encoders of `ticks_per_revolution` and an IMU with gyro noise `gyro_sigma`.
  static EstimatorSettings ForSensors(int ticks_per_revolution, double encoder_sigma, bool imu_has_angular_acceleration,
                                      double gyro_sigma, double sample_time = 1e-3);
};

class WholeBodyEstimator {
 public:
  WholeBodyEstimator(const EogModel& model, const EstimatorSettings& settings);

  // Forgets the differentiators' history.
  void Reset();

  // The measurements of this tick, filled by the caller (sizes fixed by the model).
  EogMeasurements& input() { return measurements_; }
  const EogMeasurements& measurements() const { return measurements_; }

  // The input checks on input() as it is (input_checks.h): flags in data().input_flags, flagged
  // channels repaired or made NaN. Update() runs them itself unless they ran since the last
  // update (the estimation loop runs them on the raw readings, before subtracting offsets).
  void CheckInputs();
  // Encoder path: differentiates q (and the gyro when configured), then estimates. A sensor's
  // non-finite or saturated reading is flagged, never thrown; throws std::invalid_argument for a
  // non-finite skin contact point. Allocation-free.
  void Update();
  // Oracle path: dq and ddq in input() are used as given (throws std::invalid_argument when they
  // are not finite). Allocation-free.
  void UpdateWithExactDerivatives();

  const EogModel& model() const { return model_; }
  const EogData& data() const { return data_; }
  const EstimatorSettings& settings() const { return settings_; }

 private:
  void CheckFinite() const;
  void DifferentiateGyro();
  void Estimate();

  const EogModel& model_;
  EstimatorSettings settings_;
  EogMeasurements measurements_;
  EogData data_;
  InputChecker input_checker_;
  LowPassFrontEnd low_pass_;     // used with FrontEnd::kWholeBodyDynamics
  bool inputs_checked_ = false;  // since the last update
  AdaptiveWindowDifferentiator joint_velocity_, joint_acceleration_, imu_differentiator_;
};

}  // namespace forcesim::estimator
