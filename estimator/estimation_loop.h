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
  // The robot's `calib` service called again at these times [s from the first sample, increasing,
  // after the start-up calibration]: the offsets estimated anew over as many updates, against the
  // same prediction, while the old ones stay applied; then the new ones replace them (a sensor
  // touched throughout keeps its old one).
  std::vector<double> ft_offset_recalibration_times;
};

// One recalibration: when it began and ended [s from the first sample], why, and the offsets
// before and after, per sensor in its frame.
struct FtOffsetRecalibration {
  double start = -1, end = -1;  // end -1: still under way
  bool requested = false;       // by RequestRecalibration() (false: at a scheduled time)
  std::vector<spatial::Wrench> before, after;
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

  // The calib service called now (e.g. when the contact detector has seen no contact for a
  // while): a recalibration begins at the next update, unless one is under way or there is no
  // start-up calibration; the sensors marked in `keep` (per sensor; empty: none) keep their
  // offsets. At most kMaxRequestedRecalibrations of them after each Reset(). Allocation-free.
  static constexpr int kMaxRequestedRecalibrations = 100;
  void RequestRecalibration(const std::vector<bool>& keep = {});
  bool recalibrating() const { return recalibrating_; }

  // The recalibrations begun, in order; and how many scheduled times were not reached.
  const std::vector<FtOffsetRecalibration>& recalibrations() const { return recalibrations_; }
  size_t scheduled_recalibrations_not_reached() const {
    return schedule_.ft_offset_recalibration_times.size() - next_recalibration_;
  }

  // Per F/T sensor, the side its calibration prediction comes from.
  enum class CalibrationSide { kDistal, kProximal, kNeither };
  const std::vector<CalibrationSide>& calibration_sides() const { return sides_; }

 private:
  void AddCalibrationSample(FtOffsetCalibration& calibration, const std::vector<spatial::Wrench>& raw_ft);
  void Recalibrate(double time_since_start);
  bool BeginRecalibration(double time_since_start);

  WholeBodyEstimator estimator_;
  EstimationSchedule schedule_;
  std::unique_ptr<FtOffsetCalibration> calibration_;
  std::unique_ptr<FtOffsetCalibration> recalibration_;  // the one under way, or idle
  std::vector<FtOffsetRecalibration> recalibrations_;
  std::vector<FtOffsetRecalibration> spare_records_;  // sized at construction
  size_t next_recalibration_ = 0;                     // the next scheduled time
  bool recalibrating_ = false, recalibration_requested_ = false;
  int requested_recalibrations_ = 0;
  std::vector<spatial::Wrench> raw_ft_;  // this update's readings before the offsets came off
  std::vector<CalibrationSide> sides_;
  std::vector<bool> ft_touched_;             // per F/T sensor: its predicted side touched (skin, or both declared)
  std::vector<bool> keep_requested_, keep_;  // per F/T sensor: not recalibrated (the request's, the one under way's)
  DistalContactPrediction distal_contact_;
  std::vector<spatial::Wrench> calibration_prediction_;  // per sensor, from its side
};

}  // namespace forcesim::estimator
