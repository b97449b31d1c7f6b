// The estimator as the robot's software schedules it, the same for a simulated run and for a
// recorded log: an update on every `period_samples`-th sample of the sensor streams; at start-up
// the F/T offsets calibrated over the first updates from `ft_offset_calibration_start` on, against
// the no-contact prediction and with the skin's word on which sensors are touched
// (ft_offset_calibration.h), while nothing is published; from then on the offsets subtracted from
// every reading before the estimator sees it (icub-main's wholeBodyTorqueObserver).
#pragma once

#include <memory>
#include <vector>

#include "estimator/ft_offset_calibration.h"
#include "estimator/ft_prediction.h"
#include "estimator/whole_body_estimator.h"

namespace forcesim::estimator {

struct EstimationSchedule {
  long period_samples = 1;                 // an update every k-th sample, from the first
  int ft_offset_calibration_samples = 0;   // updates that calibrate the F/T offsets (0: none)
  double ft_offset_calibration_start = 0;  // [s] from the first sample
  // Sub-graphs known to touch the world while calibrating (a sole on the floor); empty: nothing.
  // Each sensor is then predicted from its side without them: the no-contact prediction when its
  // distal side has none, else the distal-contact one (ft_prediction.h); a sensor with them on
  // both sides is not calibrated.
  std::vector<int> ft_offset_calibration_contact_subgraphs;
};

class EstimationLoop {
 public:
  EstimationLoop(const EogModel& model, const EstimatorSettings& settings, const EstimationSchedule& schedule);

  // Forgets the differentiators' history and the calibration.
  void Reset();
  // Whether the sample of this index (0 for the first since Reset()) gets an update.
  bool IsDue(long sample) const { return sample % schedule_.period_samples == 0; }

  // The measurements of this sample, raw as the sensors read them, filled by the caller.
  EogMeasurements& input() { return estimator_.input(); }

  enum class Derivatives { kDifferentiated, kExact };
  // One update on input(): the calibrated offsets subtracted from its F/T readings, the estimator
  // run (kExact: with the caller's dq and ddq, WholeBodyEstimator::UpdateWithExactDerivatives), and
  // while calibrating, this sample added to the calibration from its start time on.
  // `time_since_start` [s]: from the first sample. Returns whether the estimates are published
  // (false while calibrating). Throws std::invalid_argument as WholeBodyEstimator::Update().
  // Allocation-free.
  bool Update(double time_since_start, Derivatives derivatives = Derivatives::kDifferentiated);

  const WholeBodyEstimator& estimator() const { return estimator_; }
  const EstimationSchedule& schedule() const { return schedule_; }
  // The start-up F/T offset calibration; null when the schedule has none.
  const FtOffsetCalibration* ft_offset_calibration() const { return calibration_.get(); }

  // Per F/T sensor, the side its calibration prediction comes from.
  enum class CalibrationSide { kDistal, kProximal, kNeither };
  const std::vector<CalibrationSide>& calibration_sides() const { return sides_; }

 private:
  void AddCalibrationSample();

  WholeBodyEstimator estimator_;
  EstimationSchedule schedule_;
  std::unique_ptr<FtOffsetCalibration> calibration_;
  std::vector<CalibrationSide> sides_;
  std::vector<bool> ft_touched_;  // per F/T sensor: its predicted side touched (skin, or both declared)
  DistalContactPrediction distal_contact_;
  std::vector<spatial::Wrench> calibration_prediction_;  // per sensor, from its side
};

}  // namespace forcesim::estimator
