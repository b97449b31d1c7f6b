#include "estimator/estimation_loop.h"

#include <algorithm>

namespace forcesim::estimator {
namespace {

bool AnyOf(const std::vector<int>& subgraphs, const std::vector<int>& among) {
  return std::any_of(subgraphs.begin(), subgraphs.end(),
                     [&](int g) { return std::find(among.begin(), among.end(), g) != among.end(); });
}

// Which side of each sensor is free of the declared contacts (EstimationSchedule).
std::vector<EstimationLoop::CalibrationSide> CalibrationSides(const EogModel& model, const std::vector<int>& declared) {
  std::vector<EstimationLoop::CalibrationSide> sides;
  for (const EogForceTorqueSensor& s : model.ft_sensors()) {
    std::vector<int> proximal;
    for (int g = 0; g < static_cast<int>(model.subgraphs().size()); ++g)
      if (std::find(s.subgraphs_beyond.begin(), s.subgraphs_beyond.end(), g) == s.subgraphs_beyond.end())
        proximal.push_back(g);
    const bool distal_touched = AnyOf(s.subgraphs_beyond, declared), proximal_touched = AnyOf(proximal, declared);
    sides.push_back(!distal_touched     ? EstimationLoop::CalibrationSide::kDistal
                    : !proximal_touched ? EstimationLoop::CalibrationSide::kProximal
                                        : EstimationLoop::CalibrationSide::kNeither);
  }
  return sides;
}

}  // namespace

EstimationLoop::EstimationLoop(const EogModel& model, const EstimatorSettings& settings,
                               const EstimationSchedule& schedule)
    : estimator_(model, settings),
      schedule_(schedule),
      sides_(CalibrationSides(model, schedule.ft_offset_calibration_contact_subgraphs)),
      ft_touched_(model.ft_sensors().size(), false),
      keep_requested_(model.ft_sensors().size(), false),
      keep_(model.ft_sensors().size(), false),
      distal_contact_(model),
      calibration_prediction_(model.ft_sensors().size()) {
  const int sensors = static_cast<int>(model.ft_sensors().size());
  if (schedule_.ft_offset_calibration_samples > 0) {
    calibration_ = std::make_unique<FtOffsetCalibration>(sensors, schedule_.ft_offset_calibration_samples);
    recalibration_ = std::make_unique<FtOffsetCalibration>(sensors, schedule_.ft_offset_calibration_samples);
  }
  // every record allocated here, so that beginning one allocates nothing
  recalibrations_.reserve(schedule_.ft_offset_recalibration_times.size() + kMaxRequestedRecalibrations);
  spare_records_.assign(recalibrations_.capacity(),
                        {-1, -1, false, std::vector<spatial::Wrench>(sensors), std::vector<spatial::Wrench>(sensors)});
  raw_ft_.resize(sensors);
}

void EstimationLoop::Reset() {
  estimator_.Reset();
  if (calibration_) calibration_->Reset(), recalibration_->Reset();
  while (!recalibrations_.empty()) {  // back to the spares, their vectors kept
    spare_records_.push_back(std::move(recalibrations_.back()));
    recalibrations_.pop_back();
  }
  next_recalibration_ = 0;
  recalibrating_ = recalibration_requested_ = false;
  requested_recalibrations_ = 0;
}

bool EstimationLoop::Update(double time_since_start, Derivatives derivatives) {
  const bool calibrating = calibration_ && !calibration_->done();
  estimator_.CheckInputs();  // on the raw readings: a full scale is the sensor's own
  for (size_t i = 0; i < raw_ft_.size(); ++i) raw_ft_[i] = estimator_.input().ft[i];
  if (calibration_ && !calibrating) calibration_->Subtract(estimator_.input().ft);
  if (derivatives == Derivatives::kExact)
    estimator_.UpdateWithExactDerivatives();
  else
    estimator_.Update();
  if (!calibrating) {
    Recalibrate(time_since_start);
    return true;
  }
  if (time_since_start >= schedule_.ft_offset_calibration_start - 1e-12) AddCalibrationSample(*calibration_, raw_ft_);
  return false;
}

// A recalibration due (scheduled or requested) or under way: this update's raw readings added;
// once it has its samples, its offsets replace the applied ones (a sensor it could not calibrate
// keeps its own).
void EstimationLoop::Recalibrate(double time_since_start) {
  if (!recalibrating_ && !BeginRecalibration(time_since_start)) return;
  AddCalibrationSample(*recalibration_, raw_ft_);
  if (!recalibration_->done()) return;
  FtOffsetRecalibration& r = recalibrations_.back();
  for (size_t i = 0; i < r.after.size(); ++i) {
    const int k = static_cast<int>(i);
    if (recalibration_->samples_used(k) > 0 && !keep_[i]) calibration_->SetOffset(k, recalibration_->offsets()[i]);
    r.after[i] = calibration_->offsets()[i];
  }
  r.end = time_since_start;
  recalibrating_ = false;
}

void EstimationLoop::RequestRecalibration(const std::vector<bool>& keep) {
  if (recalibrating_) return;  // the one under way answers it
  recalibration_requested_ = true;
  for (size_t i = 0; i < keep_requested_.size(); ++i) keep_requested_[i] = i < keep.size() && keep[i];
}

// Begins the scheduled recalibration whose time has come, else a requested one; false if none.
bool EstimationLoop::BeginRecalibration(double time_since_start) {
  const std::vector<double>& times = schedule_.ft_offset_recalibration_times;
  const bool scheduled = next_recalibration_ < times.size() && time_since_start >= times[next_recalibration_] - 1e-12;
  const bool requested =
      !scheduled && recalibration_requested_ && requested_recalibrations_ < kMaxRequestedRecalibrations;
  recalibration_requested_ = false;
  if (!calibration_ || !(scheduled || requested)) return false;
  next_recalibration_ += scheduled;
  requested_recalibrations_ += requested;
  for (size_t i = 0; i < keep_.size(); ++i) keep_[i] = requested && keep_requested_[i];
  recalibration_->Reset();
  recalibrating_ = true;
  recalibrations_.push_back(std::move(spare_records_.back()));  // within the reserved capacity
  spare_records_.pop_back();
  FtOffsetRecalibration& r = recalibrations_.back();
  r.start = time_since_start;
  r.end = -1;
  r.requested = requested;
  for (size_t i = 0; i < r.before.size(); ++i) r.before[i] = calibration_->offsets()[i];
  return true;
}

// Raw readings against each sensor's prediction from its side, skipping a sample where the skin
// reports that side touched (iCub 2's foot, for its leg's sensor's distal side).
void EstimationLoop::AddCalibrationSample(FtOffsetCalibration& calibration,
                                          const std::vector<spatial::Wrench>& raw_ft) {
  const EogModel& model = estimator_.model();
  const EogData& data = estimator_.data();
  const bool any_proximal = std::find(sides_.begin(), sides_.end(), CalibrationSide::kProximal) != sides_.end();
  if (any_proximal) PredictForceTorqueWithDistalContacts(model, data, distal_contact_);
  for (size_t i = 0; i < sides_.size(); ++i) {
    const std::vector<int>& beyond = model.ft_sensors()[i].subgraphs_beyond;
    bool touched = sides_[i] == CalibrationSide::kNeither || data.input_flags.ft[i] != InputFlag::kValid ||
                   data.input_flags.all_flagged;
    for (int g = 0; g < static_cast<int>(data.subgraphs.size()) && !touched; ++g) {
      const bool distal = std::find(beyond.begin(), beyond.end(), g) != beyond.end();
      touched = data.subgraphs[g].contact && distal == (sides_[i] == CalibrationSide::kDistal);
    }
    ft_touched_[i] = touched;
    calibration_prediction_[i] =
        sides_[i] == CalibrationSide::kProximal ? distal_contact_.predicted_ft[i] : data.predicted_ft[i];
  }
  calibration.Add(raw_ft, calibration_prediction_, ft_touched_);
}

}  // namespace forcesim::estimator
