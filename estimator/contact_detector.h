// Contact detection at each proximal F/T sensor (thesis Sect. 6.3, eq. 6.1): a contact on the
// sensor's distal sub-graph shows as a difference between the measured force and the force the
// model predicts without contact (Sect. 4.3.2.1),
//   xi = || f_measured - f_predicted || > eta.
// eta comes from the no-contact statistics of that same residual: during a calibration window at
// start-up, assumed free of contact (as iCub's observer assumes for its F/T offsets), the RMS of
// the residual norm is measured per sensor and eta = k * RMS. A contact, once detected, ends when
// the residual falls below release_ratio * eta (hysteresis). Allocation-free per update.
//
// The residual is the force part (eq. 6.1 as printed, [N]) or the full wrench: the force and
// torque parts each divided by their own no-contact RMS from the calibration window,
//   r = sqrt((|df| / rms_f)^2 + (|dm| / rms_m)^2) / sqrt(2)   (dimensionless, RMS 1 without contact),
// so that a contact that shows mostly in the torque (a couple, a push near the sensor's axis) is
// seen too; eta = k then. (A part whose no-contact RMS is 0, as with noise-free sensors and the
// exact model, is divided by 1e-12 instead: any difference counts.)
#pragma once

#include <vector>

#include "estimator/spatial.h"

namespace forcesim::estimator {

struct ContactDetectorSettings {
  double calibration_time = 1.0;  // [s] of contact-free start-up that set eta
  double k = 6.0;                 // eta = k * RMS of the no-contact residual norm
  double release_ratio = 0.7;     // a contact ends below release_ratio * eta
  enum class Residual { kForce, kWrench };
  Residual residual = Residual::kForce;
};

class ContactDetector {
 public:
  // Throws std::invalid_argument for no sensors or non-positive settings.
  ContactDetector(int num_sensors, const ContactDetectorSettings& settings, double sample_time);
  void Reset();
  // One estimator update: readings and no-contact predictions per F/T sensor (same order and
  // convention).
  void Update(const std::vector<spatial::Wrench>& measured, const std::vector<spatial::Wrench>& predicted);

  bool calibrated() const { return samples_ * sample_time_ >= settings_.calibration_time; }
  const std::vector<bool>& contact() const { return contact_; }  // xi per sensor
  // eta, once calibrated: [N] for the force residual, dimensionless for the wrench's
  const std::vector<double>& threshold() const { return threshold_; }
  const std::vector<double>& residual() const { return residual_; }  // || f_m - f_p || [N], or the wrench's
  const ContactDetectorSettings& settings() const { return settings_; }

 private:
  ContactDetectorSettings settings_;
  double sample_time_;
  long samples_ = 0;              // updates since Reset()
  long calibration_samples_ = 0;  // of them, in the calibration window
  std::vector<double> sum_squares_, torque_sum_squares_, threshold_, residual_;
  std::vector<bool> contact_;
};

}  // namespace forcesim::estimator
