#include "estimator/ft_offset_calibration.h"

#include <stdexcept>

namespace forcesim::estimator {

FtOffsetCalibration::FtOffsetCalibration(int num_sensors, int samples)
    : samples_(samples), sum_(num_sensors), offsets_(num_sensors), used_(num_sensors, 0) {
  if (samples < 1) throw std::invalid_argument("F/T offset calibration: expected at least 1 sample");
}

void FtOffsetCalibration::Reset() {
  added_ = 0;
  for (spatial::Wrench& w : sum_) w = spatial::Wrench{};
  for (spatial::Wrench& w : offsets_) w = spatial::Wrench{};
  for (int& n : used_) n = 0;
}

void FtOffsetCalibration::Add(const std::vector<spatial::Wrench>& measured,
                              const std::vector<spatial::Wrench>& predicted, const std::vector<bool>& touched) {
  if (done()) return;
  for (size_t i = 0; i < sum_.size(); ++i) {
    if (touched[i]) continue;
    sum_[i].force += measured[i].force - predicted[i].force;
    sum_[i].torque += measured[i].torque - predicted[i].torque;
    ++used_[i];
  }
  if (++added_ < samples_) return;
  for (size_t i = 0; i < sum_.size(); ++i) {
    if (used_[i] == 0) continue;
    offsets_[i].force = sum_[i].force / used_[i];
    offsets_[i].torque = sum_[i].torque / used_[i];
  }
}

void FtOffsetCalibration::Subtract(std::vector<spatial::Wrench>& readings) const {
  for (size_t i = 0; i < readings.size(); ++i) {
    readings[i].force -= offsets_[i].force;
    readings[i].torque -= offsets_[i].torque;
  }
}

}  // namespace forcesim::estimator
