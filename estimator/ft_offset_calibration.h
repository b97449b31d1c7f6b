// F/T offsets as iCub's observer estimates them at start-up (icub-main wholeBodyTorqueObserver,
// 2011: calibrateOffset(10)): over the first samples, in the start-up pose, the offset of each
// sensor is the mean of measured minus predicted, the prediction being the model's reading with
// nothing touching the robot (Sect. 4.3.2.1). Later readings have the offsets subtracted. A
// sensor whose distal side the skin reports touched in a sample leaves that sample out (a contact
// force is no offset); one touched in every sample is not calibrated (offset zero), as iCub's
// legs on the ground.
#pragma once

#include <vector>

#include "estimator/spatial.h"

namespace forcesim::estimator {

class FtOffsetCalibration {
 public:
  FtOffsetCalibration(int num_sensors, int samples);
  void Reset();
  int samples() const { return samples_; }
  bool done() const { return added_ == samples_; }
  // One sample: raw readings, the no-contact prediction (per sensor in its frame) and whether
  // each sensor's distal side is touched. Ignored once done(). Allocation-free.
  void Add(const std::vector<spatial::Wrench>& measured, const std::vector<spatial::Wrench>& predicted,
           const std::vector<bool>& touched);
  // Samples that went into sensor i's offset (0: not calibrated).
  int samples_used(int i) const { return used_[i]; }
  // Subtracts the offsets (zero until done()). Allocation-free.
  void Subtract(std::vector<spatial::Wrench>& readings) const;
  // Offset per sensor, in its frame [N, N m] (zero until done()).
  const std::vector<spatial::Wrench>& offsets() const { return offsets_; }
  // Replaces sensor i's offset (a recalibration's result, estimation_loop.h).
  void SetOffset(int i, const spatial::Wrench& offset) { offsets_[i] = offset; }

 private:
  int samples_;
  int added_ = 0;
  std::vector<spatial::Wrench> sum_, offsets_;
  std::vector<int> used_;
};

}  // namespace forcesim::estimator
