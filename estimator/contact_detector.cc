#include "estimator/contact_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace forcesim::estimator {

ContactDetector::ContactDetector(int num_sensors, const ContactDetectorSettings& settings, double sample_time)
    : settings_(settings), sample_time_(sample_time) {
  if (num_sensors < 1) throw std::invalid_argument("ContactDetector: expected at least one F/T sensor");
  if (!(settings.calibration_time > 0) || !(settings.k > 0) || !(settings.release_ratio > 0) ||
      !(settings.release_ratio <= 1) || !(sample_time > 0))
    throw std::invalid_argument(
        "ContactDetector: expected calibration_time, k, sample_time > 0 and 0 < release_ratio <= 1");
  sum_squares_.assign(num_sensors, 0.0);
  torque_sum_squares_.assign(num_sensors, 0.0);
  threshold_.assign(num_sensors, 0.0);
  residual_.assign(num_sensors, 0.0);
  contact_.assign(num_sensors, false);
}

void ContactDetector::Reset() {
  samples_ = 0;
  calibration_samples_ = 0;
  std::fill(sum_squares_.begin(), sum_squares_.end(), 0.0);
  std::fill(torque_sum_squares_.begin(), torque_sum_squares_.end(), 0.0);
  std::fill(threshold_.begin(), threshold_.end(), 0.0);
  std::fill(contact_.begin(), contact_.end(), false);
}

void ContactDetector::Update(const std::vector<spatial::Wrench>& measured,
                             const std::vector<spatial::Wrench>& predicted) {
  const bool calibrating = !calibrated();
  ++samples_;
  if (calibrating) ++calibration_samples_;
  const double n = static_cast<double>(calibration_samples_);
  const bool wrench = settings_.residual == ContactDetectorSettings::Residual::kWrench;
  for (size_t i = 0; i < residual_.size(); ++i) {
    // eq. 6.1: the prediction error's force part (and torque part)
    const double force = (measured[i].force - predicted[i].force).norm();
    const double torque = (measured[i].torque - predicted[i].torque).norm();
    if (calibrating) {
      sum_squares_[i] += force * force;
      torque_sum_squares_[i] += torque * torque;
    }
    if (!wrench) {
      residual_[i] = force;
    } else {
      // normalised by the no-contact RMS of each part (so far, while calibrating)
      const double rms_f = std::max(std::sqrt(sum_squares_[i] / n), 1e-12);
      const double rms_m = std::max(std::sqrt(torque_sum_squares_[i] / n), 1e-12);
      const double f = force / rms_f, m = torque / rms_m;
      residual_[i] = std::sqrt((f * f + m * m) / 2);
    }
    if (calibrating) {
      threshold_[i] = wrench ? settings_.k : settings_.k * std::sqrt(sum_squares_[i] / n);
      continue;
    }
    contact_[i] = contact_[i] ? residual_[i] > settings_.release_ratio * threshold_[i] : residual_[i] > threshold_[i];
  }
}

}  // namespace forcesim::estimator
