#include "estimator/estimation_loop.h"

namespace forcesim::estimator {

EstimationLoop::EstimationLoop(const EogModel& model, const EstimatorSettings& settings,
                               const EstimationSchedule& schedule)
    : estimator_(model, settings), schedule_(schedule), ft_touched_(model.ft_sensors().size(), false) {
  if (schedule_.ft_offset_calibration_samples > 0)
    calibration_ = std::make_unique<FtOffsetCalibration>(static_cast<int>(model.ft_sensors().size()),
                                                         schedule_.ft_offset_calibration_samples);
}

void EstimationLoop::Reset() {
  estimator_.Reset();
  if (calibration_) calibration_->Reset();
}

bool EstimationLoop::Update(double time_since_start, Derivatives derivatives) {
  const bool calibrating = calibration_ && !calibration_->done();
  if (calibration_ && !calibrating) calibration_->Subtract(estimator_.input().ft);
  if (derivatives == Derivatives::kExact)
    estimator_.UpdateWithExactDerivatives();
  else
    estimator_.Update();
  if (!calibrating) return true;
  // raw readings against the no-contact prediction, skipping what the skin reports touched
  if (time_since_start >= schedule_.ft_offset_calibration_start - 1e-12) {
    const auto& sensors = estimator_.model().ft_sensors();
    for (size_t i = 0; i < sensors.size(); ++i) {
      ft_touched_[i] = false;  // a contact on any sub-graph beyond the sensor (iCub 2's foot, for its leg's)
      for (int g : sensors[i].subgraphs_beyond)
        ft_touched_[i] = ft_touched_[i] || estimator_.data().subgraphs[g].contact;
    }
    calibration_->Add(estimator_.measurements().ft, estimator_.data().predicted_ft, ft_touched_);
  }
  return false;
}

}  // namespace forcesim::estimator
